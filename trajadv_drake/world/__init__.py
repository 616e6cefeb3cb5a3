"""The experiment's generic blocks: a robot's plant, humans, the force they
apply, the F/T sensor, its wrench estimate, noise and dropouts, the seat,
the contacts' loads (``contact_load``), and the Meshcat scene. Imports ``common`` and ``method``."""
