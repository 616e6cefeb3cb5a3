"""docs/scenario.md: generated from the scenario dataclasses, and the ranges it
states are enforced."""

import dataclasses
import typing
from pathlib import Path

import pytest
import yaml

from trajadv_drake.apps.cli import main
from trajadv_drake.common.settings import Range
from trajadv_drake.robots.registry import ROBOTS
from trajadv_drake.robots.registry import sections as robot_sections
from trajadv_drake.runs.scenario import Scenario, ScenarioError, load_scenario
from trajadv_drake.runs.scenario_reference import PATH, markdown

ROOT = Path(__file__).resolve().parents[1]


def leaves(schema, prefix=""):
    """``(key, field, type)`` of every settable leaf, walked from the dataclasses."""
    hints = typing.get_type_hints(schema)
    for f in dataclasses.fields(schema):
        hint = hints[f.name]
        args = typing.get_args(hint)
        if dataclasses.is_dataclass(hint):
            yield from leaves(hint, f"{prefix}{f.name}.")
        elif type(None) in args:  # a robot's own section, Optional
            yield from leaves(args[0], f"{prefix}{f.name}.")
        elif args and dataclasses.is_dataclass(args[0]):
            yield from leaves(args[0], f"{prefix}{f.name}[].")
        else:
            yield f"{prefix}{f.name}", f, hint


LEAVES = list(leaves(Scenario))


def test_committed_reference_is_the_generated_one():
    assert (ROOT / PATH).read_text() == markdown(), (
        f"{PATH} is stale: run `trajadv scenario-reference --out {PATH}`")


def test_the_reference_names_the_files_it_is_made_from():
    import re

    (comment,) = re.findall(r"<!--(.*?)-->", markdown(), re.S)
    named = re.findall(r"trajadv_drake/[\w/]+\.py", comment)
    assert "trajadv_drake/runs/scenario.py" in named
    assert "trajadv_drake/method/core/config.py" in named  # Gains, Config
    for path in named:
        assert (ROOT / path).is_file(), path


def test_every_key_has_a_unit_a_meaning_a_range_and_a_row():
    committed = (ROOT / PATH).read_text()
    # One row per key, and no row for a key that is not there.
    assert committed.count("\n| `") == len(LEAVES)
    for key, f, _ in LEAVES:
        assert {"unit", "doc", "range"} <= set(f.metadata), key
        assert f.metadata["doc"], key
        assert f"| `{key}` |" in committed, key


def test_the_cli_prints_the_reference(capsys):
    assert main(["scenario-reference"]) == 0
    assert capsys.readouterr().out == markdown()


def scenario_with(key: str, value) -> str:
    """YAML setting one key (``wrenches[].x`` in a single push) to ``value``."""
    *sections, name = key.split(".")
    tree = node = {}
    for section in sections:
        if section.endswith("[]"):
            item = {}
            node[section[:-2]] = [item]
            node = item
        else:
            node = node.setdefault(section, {})
    node[name] = value
    owner = robot_sections().get(key.split(".")[0])
    if owner is not None:  # a robot's own section: in that robot's scenario
        tree["model"] = {"robot": owner}
    if len(sections) > 1 and sections[0] == "controller":
        # A controller's own section: in a scenario of a robot and mode that read it.
        robot, mode = next((robot, mode) for robot, entry in ROBOTS.items()
                           for mode in entry.controller_names()
                           if entry.controller(mode).applies(sections[1]))
        tree["controller"]["mode"] = mode
        tree["model"] = {"robot": robot}
    return yaml.safe_dump(tree)


def outside(f, hint):
    """Values just outside the field's stated range, as YAML data."""
    r = f.metadata["range"]
    values = []
    if r.choices:
        values.append("bogus")
    if r.low is not None:
        values.append(r.low if r.low_open else r.low - 1)
    if r.high is not None:
        values.append(r.high * 2 if r.high_open else r.high * 1.5)
    if r.finite and "float" in str(hint):
        values.append(float("nan"))
    if r.item_size is not None:  # a list of lists
        return ([[[v] * r.item_size] for v in values]
                + [[[0.1] * (r.item_size - 1)]])
    if r.size is not None:
        return [[v] * r.size for v in values] + [[0.1] * (r.size - 1)]
    if typing.get_origin(hint) is list:
        return [[v] for v in values]
    return values


CASES = [(key, value) for key, f, hint in LEAVES for value in outside(f, hint)]


@pytest.mark.parametrize("key, value", CASES, ids=[f"{k}={v}" for k, v in CASES])
def test_a_value_outside_the_stated_range_is_rejected_naming_its_key(key, value):
    data = scenario_with(key, value)
    with pytest.raises(ScenarioError) as error:
        load_scenario(data=data)
    message = str(error.value)
    assert "\n" not in message
    assert message.startswith(key.replace("[]", "[0]")), (data, message)


def test_every_range_has_a_case():
    # Every key with a bound, a choice, a length or finiteness (rules: below).
    ranged = {key for key, f, hint in LEAVES
              if dataclasses.replace(f.metadata["range"], rule="") != Range()
              or "float" in str(hint)}
    assert ranged == {key for key, _ in CASES}
    assert "advance_only_when_assistive" not in ranged  # a bool: any value


ARM = str(ROOT / "tests" / "six_joint_arm.urdf")
VIA = "reference: {kind: via_points, points: [[0, 0, 0.01], [0, 0, 0.02]], "
# key with a rule: a scenario that breaks it, and what the one-line error names.
RULES = {
    "duration": ("duration: 0.005\n", "duration"),
    "control_period": ("control_period: 0.0015\n", "control_period"),
    "wrenches[].ramp": ("wrenches: [{duration: .inf}]\n", "wrenches[0].ramp"),
    "human.model": ("human: {model: spring}\nwrenches: [{}]\n", "wrenches"),
    "wrenches[].start": ("duration: 2\nwrenches: [{start: 2}]\n",
                         "wrenches[0].start"),
    "sensor.dropouts[].start": ("duration: 2\nsensor: {dropouts: [{start: 3}]}\n",
                                "sensor.dropouts[0].start"),
    "reference.points": ("reference: {kind: via_points}\n", "reference.points"),
    "reference.times": (VIA + "times: [2, 1]}\n", "reference.times[1]"),
    "reference.orientations": (VIA + "times: [1, 2], orientations: [[0, 0, 0]]}\n",
                               "reference.orientations"),
    "sensor.kind": ("sensor: {kind: ideal, cutoff: 20}\n", "sensor.cutoff"),
    "model.urdf": (f"model: {{urdf: {ARM}}}\n", "model.urdf"),
    "model.base": (f"model: {{robot: urdf, urdf: {ARM}, frame: hand}}\n",
                   "model.base"),
    "model.frame": (f"model: {{robot: urdf, urdf: {ARM}, base: base}}\n",
                    "model.frame"),
    "model.ft_joint": (f"model: {{robot: urdf, urdf: {ARM}, base: base, "
                       "frame: hand}\n", "sensor.kind"),
    "model.home": ("model: {home: [0.3, 0.1, 0, 0.5, -0.3, 0]}\n", "r_knee"),
    "model.variant": ("model: {variant: iCubGenova02}\n",
                      "model.variant does not apply to model.robot: leg"),
    "controller.deformation.window": (
        "controller: {mode: deformation, deformation: {window: 0.015}}\n",
        "controller.deformation.window"),
    "human.recording": ("model: {robot: icub}\nduration: 10\nhuman: {model: recorded}\n",
                        "human.recording is required"),
    "standup.phases": ("model: {robot: icub}\nduration: 10\n"
                       "standup: {rise_time: 5, phases: [1, 1, 1]}\n", "standup.phases"),
    "plugins": ("plugins: [no_such_plugin_module]\n",
                "plugins[0]: cannot import 'no_such_plugin_module'"),
}


def test_every_rule_has_a_case():
    assert {key for key, f, _ in LEAVES if f.metadata["range"].rule} == set(RULES)


@pytest.mark.parametrize("key", RULES)
def test_each_rule_across_fields_is_stated_and_enforced(key, tmp_path, capsys):
    rule = dict((k, f) for k, f, _ in LEAVES)[key].metadata["range"].rule
    # Stated in the key's range column of docs/scenario.md...
    row = next(line for line in markdown().splitlines()
               if line.startswith(f"| `{key}` |"))
    assert f"{rule} |" in row
    text, named = RULES[key]
    scenario = tmp_path / "s.yaml"
    scenario.write_text(text)
    # ...and enforced: the joint limits when the plant is built, so run the CLI.
    assert main(["run", str(scenario), "--out", str(tmp_path / "out")]) == 2
    err = capsys.readouterr().err
    assert named in err and len(err.strip().splitlines()) == 1, err


def test_every_default_is_within_its_range():
    load_scenario(data="{}")
    load_scenario(data="wrenches: [{}]\n")
