"""``trajadv compare``: the table, the figures, and what they claim.

The runs are the command's (``conftest.compare_study``, shared with
test_docs): push (a) is at t = 8 s for 0.75 s and the spring humans hold
the foot from t = 8 s for 2 s. ``faster`` is the spring human who wants the
path run 1.5 times faster (``SPRING``).
"""

import csv
import math

import numpy as np
import pytest
from test_reproduction import legend_overlaps

from trajadv_drake.runs.closed_loop import simulate
from trajadv_drake.runs.run_log import RunLog
from trajadv_drake.runs.scenario import Scenario
from trajadv_drake.studies.comparison import (
    HUMANS,
    OFFSET,
    SLOWER,
    SPRING,
    SPRING_HUMANS,
    VARIANTS,
    run_name,
)
from trajadv_drake.studies.comparison_figures import comparison_figures
from trajadv_drake.studies.figures import plt
from trajadv_drake.studies.paper import PUSH_START, REALISTIC_SENSOR

LAWS = ("paper", "authors", "psi_ddot")
BASELINES = ("time", "impedance", "deformation")


@pytest.fixture(scope="module")
def compared(compare_study):
    out, rows = compare_study
    logs = {row.run: RunLog.load(out / "runs" / row.run) for row in rows}
    return out, {row.run: row for row in rows}, logs


def test_the_table_and_the_figures(compared):
    out, rows, _ = compared
    with open(out / "compare.csv") as f:
        table = list(csv.DictReader(f))
    # docs/design.md's columns of compare.csv, in order.
    assert tuple(table[0].keys()) == (
        "run", "law", "mode", "human", "advancement_s", "human_work_j",
        "mean_abs_force_n", "peak_force_n", "max_tracking_error_m",
        "max_abs_tau", "saturated_steps", "rms_force_n",
        "human_work_positive_j", "human_work_negative_j", "path_deviation_m",
        "log_dimensionless_jerk")
    expected = [run_name(v, h) for h in ("a", "faster", "slower", "offset")
                for v in VARIANTS]
    assert [r["run"] for r in table] == expected
    for r in table:
        law, mode = VARIANTS[r["run"].rsplit("_", 1)[0]]
        assert r["mode"] == mode
        assert r["law"] == (law if mode == "advancement" else "-")
        assert float(r["advancement_s"]) == pytest.approx(
            rows[r["run"]].advancement_s, rel=1e-5)
    lines = (out / "compare.md").read_text().splitlines()
    assert len(lines) == 2 + len(expected)
    for stem in ("compare_a", "compare_faster", "compare_slower", "compare_offset",
                 "lyapunov_a", "psi_ddot_drift"):
        for suffix in (".png", ".svg"):
            assert (out / f"{stem}{suffix}").stat().st_size > 10_000, stem


def test_no_legend_covers_data(compared):
    _, _, logs = compared
    for stem, fig in comparison_figures(logs).items():
        assert fig.legends, stem  # the legend is there, and off the data
        assert legend_overlaps(fig) == [], stem
        plt.close(fig)


def test_the_laws_advance_and_the_baselines_keep_psi_t(compared):
    _, rows, logs = compared
    for human in ("a", "faster"):
        for law in LAWS:
            # 0.1 s is 10 control periods of lead: far above any rounding.
            assert rows[run_name(law, human)].advancement_s > 0.1
    for human in HUMANS:
        for mode in BASELINES:
            log = logs[run_name(mode, human)]
            # A float sum of 10 ms steps: rounding stays below 1e-9.
            assert np.abs(log["psi"] - log["t"]).max() < 1e-9
            assert np.all(log["psi_dot"] == 1.0)


def test_time_rejects_the_push_and_impedance_yields_and_returns(compared):
    _, rows, logs = compared
    # The feedback linearization cancels the push: a few mm at most (the
    # sensor's reading is a period old; test_closed_loop's bound).
    assert rows[run_name("time", "a")].max_tracking_error_m < 3e-3
    log = logs[run_name("impedance", "a")]
    t, error = log["t"], log.tracking_error()
    # The impedance yields about f / K = 10 N / (1000 N/m) = 1 cm (the push
    # is slow against its 20 rad/s mode; the leg's coupling takes a little).
    during = (t >= PUSH_START) & (t <= PUSH_START + 0.75)
    assert 0.5e-2 < error[during].max() < 1.2e-2
    # And springs back: under 1 mm (the sensor-noise-free floor is ~0.1 mm)
    # from 0.5 s after the push.
    assert error[t >= PUSH_START + 1.25].max() < 1e-3


def test_the_spring_humans_force_follows_the_robot(compared):
    _, rows, logs = compared
    peak = {v: rows[run_name(v, "faster")].peak_force_n for v in VARIANTS}
    mean = {v: rows[run_name(v, "faster")].mean_abs_force_n for v in VARIANTS}
    # The stiffer the robot is to the person's plan, the harder they pull:
    # rejected (time) > yielded to (impedance) > advanced (paper's law).
    assert peak["time"] > peak["impedance"] > peak["paper"]
    assert mean["time"] > 1.5 * mean["paper"]
    # The logged wrench is human_hold's, which it took half a plant step
    # before the sample (at t_k - h/2, from the plant state of t_k, the one
    # logged): rebuilt here from the logged foot position and velocity and
    # the path run 1.5 times faster.
    for variant in VARIANTS:
        log = logs[run_name(variant, "faster")]
        sampled = log["t"] - 0.5 * log.scenario.plant_time_step
        holding = ((sampled >= SPRING.start)
                   & (sampled < SPRING.start + SPRING.duration))
        psi_h = SPRING.start + SPRING.speed * (sampled - SPRING.start)
        w = 2 * math.pi * log.scenario.reference.frequency
        a = log.scenario.reference.amplitude
        center = log["x"][0]  # the foot starts on the reference at psi = 0
        x_h = center + np.outer(a * np.sin(w * psi_h), [1, 0, 0])
        v_h = np.outer(SPRING.speed * a * w * np.cos(w * psi_h), [1, 0, 0])
        force = (SPRING.stiffness * (x_h - log["x"])
                 + SPRING.damping * (v_h - log["xdot"][:, :3]))
        force[~holding] = 0.0
        applied = log["wrench_applied"]
        # Same kinematics, other arithmetic: round-off (forces of ~10 N).
        np.testing.assert_allclose(applied[:, :3], force, atol=1e-9,
                                   err_msg=variant)
        assert np.abs(force).max() > 1.0 and np.all(applied[:, 3:] == 0.0)


def test_human_work_is_the_integral_of_f_dot_v(compared):
    _, rows, logs = compared
    for name, log in logs.items():
        f, v, t = log["wrench_applied"][:, :3], log["xdot"][:, :3], log["t"]
        # The trapezoid of f_k . v over each period (f_k is held over
        # [t_k, t_{k+1})): it differs from f_k . (x_{k+1} - x_k) only by the
        # curvature of x over 10 ms.
        power = np.einsum("ij,ij->i", f[:-1], v[:-1] + v[1:]) / 2
        trapezoid = float(np.sum(power * np.diff(t)))
        work = rows[name].human_work_j
        scale = float(np.sum(np.abs(power) * np.diff(t)))
        assert abs(work - trapezoid) <= 0.02 * scale + 1e-6, name
    # Pushing the foot along its motion does positive work on it.
    assert rows[run_name("paper", "a")].human_work_j > 0.1


def test_the_psi_ddot_law_does_not_drift(compared):
    """The Remark warns that psi from double integration of psi_ddot may drift.

    This law's psi_ddot drives psi_dot towards an absolute rate, so a
    rounding error in psi_dot is corrected, not integrated: once the push is
    over, psi_dot is back at 1 and psi - t stops moving.
    """
    _, _, logs = compared
    log = logs[run_name("psi_ddot", "a")]
    t, lead = log["t"], log["psi"] - log["t"]
    settled = t >= PUSH_START + 0.75 + 20 * log.scenario.psi_ddot_time_constant
    # 20 time constants: exp(-20) of the gap; a gate the sensor noise opens
    # would add a step of < 0.1 ms.
    assert np.abs(log["psi_dot"][settled] - 1.0).max() < 1e-6
    assert np.ptp(lead[settled]) < 1e-4
    assert lead[settled][0] > 1.0  # the lead it gained stays
    # With no push at all (and the sensor noise), psi = t as for the paper's law.
    quiet = simulate(Scenario(duration=4.0, law="psi_ddot",
                              sensor=REALISTIC_SENSOR))
    assert np.abs(quiet["psi"] - quiet["t"]).max() < 1e-9


def spring_force(log, person):
    """The spring person's held force, rebuilt from the logged foot and their plan.

    As above: sampled half a plant step before each logged sample; the path
    ``speed`` times as fast, displaced by ``offset`` along the minimum-jerk
    ramp ``10 s^3 - 15 s^4 + 6 s^5`` over ``offset_time``.
    """
    sampled = log["t"] - 0.5 * log.scenario.plant_time_step
    holding = (sampled >= person.start) & (sampled < person.start + person.duration)
    psi_h = person.start + person.speed * (sampled - person.start)
    w = 2 * math.pi * log.scenario.reference.frequency
    a = log.scenario.reference.amplitude
    tau = np.clip((sampled - person.start) / person.offset_time, 0.0, 1.0)
    ramp = tau**3 * (10 - 15 * tau + 6 * tau**2)
    ramp_rate = 30 * tau**2 * (1 - tau) ** 2 / person.offset_time
    offset = np.asarray(person.offset)
    x_h = (log["x"][0] + np.outer(a * np.sin(w * psi_h), [1, 0, 0])
           + np.outer(ramp, offset))
    v_h = (np.outer(person.speed * a * w * np.cos(w * psi_h), [1, 0, 0])
           + np.outer(ramp_rate, offset))
    force = (person.stiffness * (x_h - log["x"])
             + person.damping * (v_h - log["xdot"][:, :3]))
    force[~holding] = 0.0
    return force


def test_the_slower_and_the_offset_person_pull_towards_their_plan(compared):
    _, _, logs = compared
    assert SPRING_HUMANS["slower"] is SLOWER and SPRING_HUMANS["offset"] is OFFSET
    for human in ("slower", "offset"):
        for variant in VARIANTS:
            log = logs[run_name(variant, human)]
            # Same kinematics, other arithmetic: round-off (forces of ~10 N).
            np.testing.assert_allclose(log["wrench_applied"][:, :3],
                                       spring_force(log, SPRING_HUMANS[human]),
                                       atol=1e-9, err_msg=f"{variant} {human}")


def test_which_controller_serves_whom(compared):
    out, rows, _ = compared
    rms = {(v, h): rows[run_name(v, h)].rms_force_n for v in VARIANTS
           for h in SPRING_HUMANS}
    # Every one-sided law, and the rejecting controller, make the slower
    # person pull as hard (the laws only hurry; 2 %: the sensor noise);
    # the two-sided law lets them slow it, at under a fifth of that force,
    # and phase stopping at under a third.
    for variant in ("paper", "authors", "psi_ddot"):
        assert rms[variant, "slower"] == pytest.approx(rms["time", "slower"], rel=0.02)
    assert rms["paper_two_sided", "slower"] < 0.2 * rms["time", "slower"]
    assert rms["phase_stopping", "slower"] < 0.33 * rms["time", "slower"]
    # They asked for (1 - 0.5) x 2 s = 1 s less; the two-sided law gives
    # more than half of it, and none of it to the one-sided paper's law.
    asked = (1 - SLOWER.speed) * SLOWER.duration
    assert -asked < rows[run_name("paper_two_sided", "slower")].advancement_s < -asked / 2
    assert rows[run_name("paper", "slower")].advancement_s > -0.05
    # Phase stopping only slows: the faster person pulls harder against it
    # than against the controller that rejects them.
    assert rms["phase_stopping", "faster"] > rms["time", "faster"]
    # Across the path no law has a correction: the offset person pulls as
    # hard as against the rejecting controller; the deformation yields most.
    for variant in ("paper", "paper_two_sided", "authors", "psi_ddot"):
        assert rms[variant, "offset"] == pytest.approx(rms["time", "offset"], rel=0.02)
    assert rms["deformation", "offset"] < 0.6 * rms["impedance", "offset"]
    # serves.md names the least effort for each person, and bolds it.
    for line in (out / "serves.md").read_text().splitlines()[2:]:
        cells = [c.strip() for c in line.strip("|").split("|")]
        human, best = cells[0], cells[-1]
        assert best == min(VARIANTS, key=lambda v: rms[v, human])
        assert f"**{rms[best, human]:.2f}**" in cells


def test_the_metrics_columns_are_the_summaries(compared):
    _, rows, logs = compared
    for name, log in logs.items():
        s = log.summary()
        for key in ("rms_force_n", "human_work_positive_j", "human_work_negative_j",
                    "path_deviation_m", "log_dimensionless_jerk"):
            assert getattr(rows[name], key) == s[key], (name, key)
        # The work split adds up to the human's work.
        assert s["human_work_positive_j"] + s["human_work_negative_j"] == \
            pytest.approx(rows[name].human_work_j, rel=1e-9, abs=1e-12)
        # Only the deformation tracks a trajectory off the scenario's path.
        if name.startswith("deformation_"):
            assert s["path_deviation_m"] > s["max_tracking_error_m"]
        else:
            assert s["path_deviation_m"] == s["max_tracking_error_m"]
