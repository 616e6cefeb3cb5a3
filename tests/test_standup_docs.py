"""docs/standup.md and the "Standing up" section of docs/performance.md: every number is
the code's constant, the plant's, or the stored benchmark's and sweep's."""

import json
from pathlib import Path

import numpy as np
import pytest
from test_docs import assert_stated, block, flat, numbers, shown_as, table_rows, text_of

from trajadv_drake.method.whole_body.contacts import Contact
from trajadv_drake.method.whole_body.momentum_choice import posture_damping
from trajadv_drake.robots import icub_seated, icub_standup
from trajadv_drake.robots import icub_whole_body as wb
from trajadv_drake.robots.icub_standup import DEFAULT_SCENARIO
from trajadv_drake.runs.closed_loop import build_closed_loop
from trajadv_drake.runs.scenario import load_scenario

ROOT = Path(__file__).resolve().parents[1]
PAGE = "docs/standup.md"
BLOCKS = ("model", "controller", "plan", "damping", "numbers", "sweep", "help-design",
          "study", "study-text", "authors", "authors-text", "validation-intro", "validation",
          "validation-text", "validation-pulls-intro", "validation-pulls",
          "validation-pulls-text", "validation-prri")


def stored() -> dict:
    return json.loads(text_of("docs/performance/standup.json"))


@pytest.fixture(scope="module")
def built():
    """The default stand-up's closed loop."""
    return build_closed_loop(load_scenario(data=DEFAULT_SCENARIO))


def control_period() -> float:
    return load_scenario(data=DEFAULT_SCENARIO).control_period


def test_the_page_has_no_number_outside_its_checked_blocks():
    import re

    text = text_of(PAGE)
    for name in BLOCKS:
        text = text.replace(block(text, name), " ")
    text = re.sub(r"```.*?```", " ", text, flags=re.S)
    # The one citation's year.
    assert numbers(flat(text)) <= numbers("IROS 2016"), sorted(numbers(flat(text)))


def test_the_model_block_is_the_plant(built):
    plant = built.plant
    mass = plant.CalcTotalMass(plant.CreateDefaultContext())
    spheres = {"sole": 4, "thigh": 4}  # the generated URDF's, counted below
    urdf = text_of("models/icub_whole_body.urdf")
    assert urdf.count(f'<sphere radius="{wb.SOLE_RADIUS:g}"') == 2 * spheres["sole"]
    assert urdf.count(f'<sphere radius="{wb.THIGH_RADIUS:g}"') == 2 * spheres["thigh"]
    assert wb.MU == 1.0 and wb.STIFFNESS == 1e5
    assert_stated(block(text_of(PAGE), "model"), [
        "iCub 2.5", f"({mass:.2f} kg in all)", f"{plant.num_actuators()} actuated joints",
        f"at a {icub_seated.TIME_STEP * 1e3:g} ms step",
        f"{spheres['sole']} per sole, radius {wb.SOLE_RADIUS * 1e3:g} mm",
        f"{spheres['thigh']} per thigh, radius {wb.THIGH_RADIUS * 1e3:g} mm",
        f"friction {wb.MU:g} everywhere", "10^5 N/m", "`iCubGenova02`, the authors'"])


def test_the_controller_block_is_the_controllers_settings(built):
    settings = built.method.config.gains.momentum  # what its controller was built with
    stiffness = icub_standup.POSTURE_STIFFNESS.values()
    contact = icub_standup.contacts()[0]
    assert contact.mu == icub_standup.MU == 1.0 / 3.0
    assert all(c.f_min == Contact.f_min for c in icub_standup.contacts())
    rows = len(icub_standup.contacts()) * 6
    assert rows == 24 and built.plant.num_actuators() == 23
    assert np.max(built.method.controller.torque_limits) == settings.torque_limit
    assert_stated(block(text_of(PAGE), "controller"), [
        f"every {control_period() * 1e3:g} ms",
        f"limited to {settings.torque_limit:g} N m",
        f"= {settings.kp_com:g} 1/s^2",
        f"({min(stiffness)} to {max(stiffness)} N m/rad",
        "friction 1/3", f"`f_min` {Contact.f_min:g} N",
        f"has {rows} contact rows for {built.plant.num_actuators()} joints",
        f"damped by {settings.pinv_damping:g}", "`Reg.pinvDamp` is 1"])


def test_the_plan_block_is_the_plan_and_the_stored_run():
    phases = icub_standup.Phases()
    scenario = icub_standup.Phases.of(1.0, 6.5)
    assert scenario == phases  # scenarios/standup.yaml's start and rise_time
    summary = stored()["summary"]
    section = load_scenario(data=DEFAULT_SCENARIO).standup
    forward = icub_standup.FORWARD_COM
    assert forward[1] == 0.0 and forward[2] < 0.0
    assert_stated(block(text_of(PAGE), "plan"), [
        "1. balance", "2. lean", "3. transfer", "4. rise",
        f"until psi = {phases.balance:g} s",
        f"the CoM {forward[0] * 100:g} cm forward and {-forward[2] * 100:g} cm down",
        f"until psi = {phases.forward:g} s",
        f"at least {icub_standup.TRANSFER_X * 1e3:g} mm in front of the heels",
        f"until psi = {phases.seat_off:g} s",
        f"standing at psi = {phases.rise:g} s",
        f"`standup.rise_time`, {phases.rise - phases.balance:g} s",
        f"at least {section.seat_off_dwell:g} s into the lean",
        f"exceeds {section.seat_off_load:g} N (`standup.seat_off_load`)",
        f"when psi is {section.unload_time:g} s (`standup.unload_time`)",
        f"over at least {section.unload_time:g} s of psi",
        f"with {summary['feet_load_at_seat_off']:.0%} of the weight on the feet",
        f"the seat carries nothing from {summary['seat_off_s']:.2f} s on"])
    # "the load rule fires": before the plan's rule could, within the dwell's
    # window; the measured seat-off follows the release.
    assert summary["seat_release_rule"] == "load"
    assert (phases.balance + section.seat_off_dwell <= summary["seat_release_s"]
            < phases.seat_off - section.unload_time < summary["seat_off_s"])


def test_the_damping_block_is_the_gains(built):
    plant, body = built.plant, built.station.world.controller_data
    T = control_period()
    ratio = built.method.config.gains.momentum.damping_ratio
    names = [plant.get_joint_actuator(a).joint().name()
             for a in plant.GetJointActuatorIndices()]
    # The postural gains the momentum-based choice gives its controller.
    kp = np.asarray(body.posture_stiffness)
    kd = posture_damping(plant, body.posture_start, kp, ratio, T)
    assert list(kp) == [icub_standup.POSTURE_STIFFNESS[n] for n in names]
    capped = int(np.sum(kd < ratio * kp))
    i = names.index("l_shoulder_yaw")
    inertia = kd[i] * T  # the cap binds there: kd = I / T
    assert kd[i] < ratio * kp[i]
    old = ratio * kp[i]
    assert old * T / inertia > 2.0  # the held damping reversed the joint
    assert_stated(block(text_of(PAGE), "damping"), [
        f"At the authors' {T * 1e3:g} ms period",
        f"{ratio:g} of the stiffness",
        f"{old:g} N m s/rad on the shoulder yaw", f"is {inertia:.4f} kg m^2",
        "`kd T / I > 2`", f"I` was {old * T / inertia:.1f}",
        f"`min({ratio:g} kp, I / T)`", "keeps a factor 2",
        f"binds on {capped} of the {len(names)} joints",
        f"becomes {kd[i]:.2f} N m s/rad", "a 2 ms loop"])


def test_the_numbers_block_is_the_stored_benchmark():
    from trajadv_drake.robots.icub_standup_verdict import STAND_TOL

    data = stored()
    s = data["summary"]
    assert s["stood_up"] and not s["fell"] and s["qp_failures"] == 0 and s["error"] is None
    assert_stated(block(text_of(PAGE), "numbers"), [
        f"for {data['duration_s']:g} s",
        f"within {STAND_TOL * 1e3:g} mm of the standing CoM",
        f"from {s['time_to_stand_s']:.2f} s", f"goes at {s['seat_off_s']:.2f} s",
        f"at least {s['min_cop_margin_m'] * 1e3:.1f} mm inside",
        f"more than {s['max_foot_slip_m'] * 1e3:.2f} mm",
        f"ends {s['final_com_error_m'] * 1e3:.1f} mm from",
        f"RMS is {s['leg_torque_rms_nm']:.2f} N m",
        f"at {data['closed_loop_rtf']:.2f}x real time",
        f"bare robot's {data['bare_rtf']:.2f}x",
        f"(a ratio of {data['rtf_ratio']:.2f})",
        f"takes {data['control_ms_median']:.2f} ms an update",
        f"its QP {data['qp_ms_median']:.2f} ms of it"])
    assert data["control_period_s"] == control_period()


def test_the_performance_section_is_the_stored_benchmark():
    data = stored()
    page = text_of("docs/performance.md")
    rows = table_rows(block(page, "standup"))
    assert len(rows) == 10
    for _, key, value in rows:
        assert shown_as(data[key.strip("`")], value) == value, key
    goals = table_rows(block(page, "standup-goals"))
    assert [row[1].strip("`") for row in goals] == list(data["goals"])
    for goal, key, met in goals:
        assert goal == key.strip("`")
        assert met == ("yes" if data["goals"][goal] else "no"), goal
    # "The QP is a third to a half of the controller's update".
    assert 0.25 < data["qp_ms_median"] / data["control_ms_median"] < 0.6
    section = page[page.index("## Standing up"):page.index("## Comparing two versions")]
    text = section.replace(block(page, "standup"), " ").replace(
        block(page, "standup-goals"), " ")
    import re

    text = re.sub(r"```.*?```", " ", text, flags=re.S)
    assert numbers(flat(text)) == set(), sorted(numbers(flat(text)))


def test_the_sweep_block_is_the_stored_sweep():
    import csv

    import yaml

    spec = yaml.safe_load(text_of("sweeps/standup.yaml"))
    with open(ROOT / "docs" / "sweeps" / "standup" / "sweep.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    heights = spec["grid"]["standup.seat_height"]
    rises = spec["grid"]["standup.rise_time"]
    assert len(rows) == len(heights) * len(rises)
    assert (heights[0], heights[-1]) == icub_standup.SEAT_RANGE
    base = yaml.safe_load(text_of("scenarios/standup.yaml"))
    default = base["standup"]["rise_time"]
    assert rises[0] == default and all(r < default for r in rises[1:])
    for row in rows:  # stable is stood up, and a run that did not says why
        assert row["stable"] == row["stood_up"]
        assert (row["why_not"] == "") == (row["stood_up"] == "True"), row

    def at(rise):
        return [r for r in rows if float(r["standup.rise_time"]) == rise]

    def stood(rise):
        return [float(r["standup.seat_height"]) for r in at(rise) if r["stood_up"] == "True"]

    for rise in rises[:4]:
        assert stood(rise) == heights
    assert stood(rises[4]) == heights[1:-1]
    fastest = [r for r in at(rises[4]) if r["stood_up"] == "True"]
    margin = min(float(r["min_cop_margin_m"]) for r in at(default))
    slip = max(float(r["max_foot_slip_m"]) for r in at(default))
    edge = [r for r in rows if r["stood_up"] == "True"
            and float(r["standup.rise_time"]) < default
            and float(r["min_cop_margin_m"]) < 1e-4]
    assert all(r in edge for r in fastest) and margin > 0.01
    assert all(r["fell"] == "True" for r in rows if r["stood_up"] == "False")
    assert_stated(block(text_of(PAGE), "sweep"), [
        f"at {len(heights)} seat heights, {heights[0]:g} to {heights[-1]:g} m",
        f"default {default:g} s",
        "faster rises of " + ", ".join(f"{r:g}" for r in rises[1:-1]) + f" and {rises[-1]:g} s",
        f"{len(rows)} runs of {base['duration']:g} s",
        f"at least {margin * 1e3:.1f} mm inside", f"more than {slip * 1e3:.2f} mm",
        f"the {rises[1]:g} s, {rises[2]:g} s and {rises[3]:g} s rises stand",
        f"The {rises[4]:g} s rise falls from the lowest and the highest seat",
        f"from the {len(heights) - 2} between",
        f"up to {max(float(r['max_foot_slip_m']) for r in fastest) * 1e3:.2f} mm of slip",
        "(a margin under 0.1 mm)", f"in {len(edge)} of the runs that stand"])


def test_the_help_design_block_is_the_code():
    from trajadv_drake.studies.standup_study import CONTROLLERS

    hands = 2
    assert_stated(block(text_of(PAGE), "help-design"), [
        f"at most {icub_standup.MAX_HELP:g} N", f"the {6 * hands} values",
        "the authors' 2.5", "which `scenarios/standup.yaml` has too"])
    assert all("psi_dot_upper: 2.5" in keys for keys in CONTROLLERS.values())
    assert load_scenario(ROOT / "scenarios" / "standup.yaml").psi_dot_upper == 2.5


def _study_rows() -> dict:
    import csv

    with open(ROOT / "docs" / "standup" / "standup.csv", newline="") as f:
        return {(row["condition"], row["controller"]): row for row in csv.DictReader(f)}


def test_the_study_table_and_text_are_the_stored_study():
    from trajadv_drake.studies.standup_study import CONDITIONS

    page = text_of(PAGE)
    stored_table = text_of("docs/standup/standup.md").strip()
    assert block(page, "study").strip() == stored_table
    rows = _study_rows()
    assert len(rows) == 12  # six conditions, two controllers
    normal, help_ = rows[("normal", "advancement")], rows[("help", "advancement")]
    help_time = rows[("help", "time")]
    spring, spring_time = rows[("spring_faster", "advancement")], rows[("spring_faster", "time")]
    sooner = float(normal["time_to_stand_s"]) - float(help_["time_to_stand_s"])
    spring_sooner = float(spring_time["time_to_stand_s"]) - float(spring["time_to_stand_s"])
    assert_stated(block(page, "study-text"), [
        "acts from 1 s for 6 s", "(`psi_dot_upper` 2.5 in both)",
        f"stands {sooner:.2f} s sooner",
        f"down from {float(normal['leg_torque_rms_nm']):.2f} to "
        f"{float(help_['leg_torque_rms_nm']):.2f} N m",
        f"psi {float(help_['advancement_s']):.2f} s ahead",
        f"({float(help_time['leg_torque_rms_nm']):.2f} N m)",
        "(200 N/m, wanting", "the plan 1.25 times as fast",
        f"stand {spring_sooner:.2f} s sooner",
        f"does {float(spring['human_work_j']):.2f} J of work at the hands against "
        f"{float(spring_time['human_work_j']):.2f} J"])
    assert "start: 1.0, duration: 6.0" in CONDITIONS["help"]
    assert "stiffness: 200, speed: 1.25" in CONDITIONS["spring_faster"]
    assert {row["holds"] for row in rows.values()} == {"pass"}
    # The stored verdicts are check_claims' on the stored numbers.
    from trajadv_drake.studies.standup_study import check_claims

    typed = [{"condition": r["condition"], "controller": r["controller"],
              "stood_up": r["stood_up"] == "True",
              "time_to_stand_s": float(r["time_to_stand_s"]) if r["time_to_stand_s"] else None,
              "advancement_s": float(r["advancement_s"]),
              "leg_torque_rms_nm": float(r["leg_torque_rms_nm"])} for r in rows.values()]
    assert [r["holds"] for r in check_claims(typed)] == [r["holds"] for r in rows.values()]
    # The claims: help advances psi and stands sooner; the others keep psi = t.
    for condition in ("oppose", "across", "noise"):
        for controller in ("advancement", "time"):
            row = rows[(condition, controller)]
            assert abs(float(row["advancement_s"])) < 1e-3 and row["stood_up"] == "True"
    assert abs(float(help_time["advancement_s"])) < 1e-3


def test_the_study_figure_is_the_stored_study(tmp_path):
    """``diagrams/standup_study.png`` is the summary figure of the stored rows."""
    from trajadv_drake.studies import standup_study_figures as figures

    rows = [{"condition": r["condition"], "controller": r["controller"],
             **{k: float(r[k]) if r[k] else None
                for k in ("time_to_stand_s", "leg_torque_rms_nm")}}
            for r in _study_rows().values()]
    path = figures.save_figure(figures.summary_figure(rows), tmp_path / "summary.png")
    assert path.read_bytes() == (ROOT / "diagrams" / "standup_study.png").read_bytes()


def test_the_authors_block_is_both_scenario_files_and_the_authors_stand_up():
    """The table's two columns are the files' values (the default's from the
    defaults where scenarios/standup.yaml leaves a key out), and the authors'
    file stands up with the seat released by the load rule."""
    from trajadv_drake.runs.closed_loop import simulate

    default = load_scenario(ROOT / "scenarios" / "standup.yaml")
    authors = load_scenario(ROOT / "scenarios" / "standup_authors.yaml")

    def value(scenario, key):
        for part in key.split("."):
            scenario = getattr(scenario, part)
        return scenario

    rows = table_rows(block(text_of(PAGE), "authors"))
    assert len(rows) == 13
    for key, mine, theirs, _ in rows:
        key = key.strip("`")
        assert shown_as(value(default, key), mine) == mine, key
        assert shown_as(value(authors, key), theirs) == theirs, key
    assert_stated(block(text_of(PAGE), "authors-text"), [
        f"at the authors' {authors.standup.seat_off_load:g} N",
        f"Their friction {authors.standup.friction:g}",
        "their `KD_COM` is 0",
        "default's is 1/3"])
    assert icub_standup.MU == 1.0 / 3.0
    summary = simulate(authors).summary()
    assert summary["stood_up"] and summary["seat_release_rule"] == "load", summary
    # After the dwell (the real robot's state 3 starts at its end, 4.52 s),
    # before the plan's rule would release it.
    phases = icub_standup.Phases.of(authors.standup.start, authors.standup.rise_time)
    start = authors.standup.start + authors.standup.seat_off_dwell
    assert start <= summary["seat_release_s"] < phases.seat_off - authors.standup.unload_time
