"""The robots, the only place that names iCub's links: the leg, the arm,
their model generation from icub-models, and the registry of ``model.robot``
names. Imports ``common`` and ``world``."""
