"""A scenario's ``plugins``: the modules it imports before the rest is read.

A plugin registers laws (``laws.register``) and controllers
(``choices.register_controller``) of its own when it is imported; their
names and settings are then a scenario's like the built-in ones, since the
registries are read whenever a scenario is checked. ``load_scenario``
imports a scenario's plugins before it reads anything else of it, and an
unpickled ``Scenario`` (in a worker process) its own.
"""

from __future__ import annotations

import importlib

from .scenario_yaml import ScenarioError, check_types


def use_plugins(plugins, key: str = "plugins") -> None:
    """Imports each module that ``plugins`` names; ScenarioError naming the
    first that cannot be, as ``key[i]``."""
    check_types(list[str], plugins, key)
    for i, name in enumerate(plugins):
        try:
            importlib.import_module(name)
        except ImportError as e:
            raise ScenarioError(f"{key}[{i}]: cannot import {name!r}: {e}") from None
        except Exception as e:  # the module's own error, on one line
            first = str(e).splitlines()[0] if str(e) else ""
            raise ScenarioError(f"{key}[{i}]: cannot import {name!r}: "
                                f"{type(e).__name__}: {first}") from None
