"""One run, from a scenario to its log, for every robot: the scenario and its
YAML contract, the station (any robot's world), the closed loop, the logger
and ``log.npz``, the checks before a run, the warnings and the run's
verdict; and many runs from shared prefixes (``branching``). Imports the
layers below."""
