"""One run, from a scenario to its log: the scenario and its YAML contract,
the station, the closed loop, the logger and ``log.npz``, the checks before
a run, the warnings and the run's verdict; and many runs from shared
prefixes (``branching``); the whole-body stand-up (``standup``, ``standup_log``,
``standup_run``). Imports the layers below."""
