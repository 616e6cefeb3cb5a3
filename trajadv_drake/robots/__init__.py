"""The robots, the only place that names iCub's links: the leg, the arm,
their model generation from icub-models, the whole body seated and its
stand-up plan (``icub_seated``, ``icub_standup``), and the registry of
``model.robot`` names. Imports ``common`` and ``world``."""
