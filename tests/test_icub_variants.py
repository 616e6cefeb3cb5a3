"""``model.variant``: the whole-body iCub of any installed icub-models robot."""

from __future__ import annotations

import numpy as np
import pytest
from pydrake.systems.framework import DiagramBuilder

from trajadv_drake.common.errors import InputError
from trajadv_drake.robots import icub_seated, icub_variants
from trajadv_drake.robots import icub_whole_body as wb
from trajadv_drake.runs.scenario import ScenarioError, dump_scenario, load_scenario


@pytest.fixture(scope="module")
def genova02(tmp_path_factory):
    """iCubGenova02 (the authors' robot-helper's) generated into a fresh cache."""
    cache = tmp_path_factory.mktemp("cache")
    mp = pytest.MonkeyPatch()
    mp.setenv("XDG_CACHE_HOME", str(cache))
    yield icub_variants.variant_model("iCubGenova02"), cache
    mp.undo()


def test_the_default_variant_is_the_committed_model():
    assert icub_variants.variant_model("") == icub_variants.variant_model(wb.SOURCE_ROBOT)
    assert icub_variants.variant_model("") == icub_seated.MODEL_FILE


def test_a_variant_is_generated_once_into_the_cache_byte_stable(genova02, tmp_path):
    path, cache = genova02
    assert path.is_file() and cache in path.parents
    assert "icub-models" in path.read_text()[:2000] and "iCubGenova02" in path.read_text()[:2000]
    before = path.stat().st_mtime_ns
    assert icub_variants.variant_model("iCubGenova02") == path  # cached: not rewritten
    assert path.stat().st_mtime_ns == before
    again = wb.generate(tmp_path / "again", "iCubGenova02")
    assert again.read_bytes() == path.read_bytes()
    # It has the authors' 23 joints, actuated in their order, and the contact frames.
    plant = icub_seated.add_standup_plant(DiagramBuilder(), 0.20, model_file=path)
    plant.Finalize()
    names = [plant.get_joint_actuator(a).joint().name() for a in plant.GetJointActuatorIndices()]
    assert names == list(wb.ACTUATED)
    for frame in wb.CONTACT_FRAMES:
        assert plant.HasFrameNamed(frame)
    q = icub_seated.seated_posture(plant, 0.20)
    assert np.all(np.isfinite(q))


def test_a_variant_that_is_not_there_or_lacks_a_joint_is_refused_in_one_line(tmp_path,
                                                                           monkeypatch):
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path))
    with pytest.raises(ScenarioError, match="^model.variant must be a robot of icub-models"):
        load_scenario(data="model: {robot: icub, variant: nope}\n")
    with pytest.raises(InputError, match="^model.variant 'left_hand_mk3': the model has "
                                         "no joint 'torso_pitch'$"):
        icub_variants.variant_model("left_hand_mk3")
    assert not any(tmp_path.rglob("*.urdf"))  # nothing half-written
    with pytest.raises(ScenarioError, match="^model.variant does not apply to model.robot: leg$"):
        load_scenario(data="model: {variant: iCubGenova02}\n")


def test_the_variant_is_written_only_for_the_icub():
    icub = load_scenario(data="model: {robot: icub, variant: iCubGenova02}\n")
    assert "variant: iCubGenova02" in dump_scenario(icub)
    assert "variant" not in dump_scenario(load_scenario(data="{}"))


def test_the_authors_robot_helper_stands_up(genova02, monkeypatch):
    """iCubGenova02 on the default plan compressed to a 3.7 s rise stands, the
    seat released by the plan's rule (the dwell outlasts this lean)."""
    from trajadv_drake.runs.closed_loop import simulate

    _, cache = genova02
    monkeypatch.setenv("XDG_CACHE_HOME", str(cache))
    summary = simulate(load_scenario(data=(
        "duration: 5.0\npsi_dot_upper: 1.0\nmodel: {robot: icub, variant: iCubGenova02}\n"
        "standup: {start: 0.3, rise_time: 3.7}\n"))).summary()
    assert summary["stood_up"] and summary["max_foot_slip_m"] < 0.005, summary
