"""The stand-up study's figures: a PNG per condition and a summary, the panels
drawing the runs' arrays, and ``standup_study`` writing them with its tables."""

import matplotlib.pyplot as plt
import numpy as np

from trajadv_drake.studies import standup_study
from trajadv_drake.studies.standup_study_figures import (
    condition_figure,
    summary_figure,
    write_study_figures,
)


def _arrays(seed: int, helper: bool) -> dict:
    """A run's arrays as log.npz names them, random values; without a helper
    the hands' applied wrench is zero (a stand-up's scripted helper pulls nothing)."""
    rng = np.random.default_rng(seed)
    t = np.arange(0.0, 2.0, 0.01)
    return {"t": t, "psi": t + rng.uniform(0, 0.5, len(t)), "com": rng.normal(size=(len(t), 3)),
            "com_d": rng.normal(size=(len(t), 3)), "tau": rng.normal(size=(len(t), 23)),
            "wrench_applied": (rng.normal(size=(len(t), 12)) if helper
                               else np.zeros((len(t), 12)))}


def _runs() -> dict:
    return {("help", "advancement"): _arrays(0, True), ("help", "time"): _arrays(1, True),
            ("normal", "advancement"): _arrays(2, False), ("normal", "time"): _arrays(3, False)}


ROWS = [{"condition": "help", "controller": "advancement", "time_to_stand_s": 6.05,
         "leg_torque_rms_nm": 3.91},
        {"condition": "help", "controller": "time", "time_to_stand_s": 6.96,
         "leg_torque_rms_nm": 4.28},
        {"condition": "normal", "controller": "advancement", "time_to_stand_s": None,
         "leg_torque_rms_nm": 4.68},
        {"condition": "normal", "controller": "time", "time_to_stand_s": 6.96,
         "leg_torque_rms_nm": 4.68}]


def _line(ax, label):
    (line,) = [ln for ln in ax.get_lines() if ln.get_label() == label]
    return line


def test_a_condition_figure_draws_both_controllers_arrays():
    runs = _runs()
    fig = condition_figure("help", runs)
    ax_x, ax_z, ax_lead, ax_force = fig.axes
    for controller in ("advancement", "time"):
        a = runs[("help", controller)]
        np.testing.assert_array_equal(_line(ax_x, f"{controller}: CoM").get_ydata(),
                                      a["com"][:, 0])
        np.testing.assert_array_equal(_line(ax_x, f"{controller}: reference").get_ydata(),
                                      a["com_d"][:, 0])
        np.testing.assert_array_equal(_line(ax_z, f"{controller}: CoM").get_ydata(),
                                      a["com"][:, 2])
        np.testing.assert_array_equal(_line(ax_lead, controller).get_ydata(),
                                      a["psi"] - a["t"])
        # [force; torque] per hand, left then right: the forces summed.
        both = a["wrench_applied"][:, 0:3] + a["wrench_applied"][:, 6:9]
        for i, name in enumerate(("forward", "lateral", "up")):
            np.testing.assert_array_equal(
                _line(ax_force, f"{controller}: {name}").get_ydata(), both[:, i])
    assert len(ax_x.get_lines()) == 4  # only the help condition's runs
    plt.close(fig)
    fig = condition_figure("normal", runs)  # no helper: a zero force
    assert not np.any(_line(fig.axes[3], "time: up").get_ydata())
    plt.close(fig)


def test_the_summary_bars_are_the_rows():
    fig = summary_figure(ROWS)
    stand, torque = fig.axes
    bars = [p.get_height() for p in stand.patches]
    # advancement's bars first (help, normal), then time's.
    np.testing.assert_array_equal(bars, [6.05, np.nan, 6.96, 6.96])
    assert "no stand" in [t.get_text() for t in stand.texts]
    np.testing.assert_array_equal([p.get_height() for p in torque.patches],
                                  [3.91, 4.68, 4.28, 4.68])
    plt.close(fig)


def test_the_figures_are_written_and_the_same_bytes_twice(tmp_path):
    paths = write_study_figures(_runs(), ROWS, tmp_path / "a")
    assert [p.name for p in paths] == ["standup_help.png", "standup_normal.png",
                                      "standup_summary.png"]
    again = write_study_figures(_runs(), ROWS, tmp_path / "b")
    for p, q in zip(paths, again):
        assert p.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert p.read_bytes() == q.read_bytes()


def test_the_study_writes_its_figures_with_its_tables(tmp_path, monkeypatch):
    """``standup_study`` (``trajadv standup --out D``) keeps each run's arrays and
    draws them: the runs stand in for the simulations."""
    made = []

    class FakeLog:
        """A ``RunLog``'s arrays, items and summary."""

        def __init__(self, arrays, summary):
            self.arrays, self._summary = arrays, summary

        def __getitem__(self, name):
            return self.arrays[name]

        def summary(self):
            return dict(self._summary)

    def fake_simulate(scenario):
        a = _arrays(len(made), bool(scenario.wrenches))
        made.append(a)
        return FakeLog(a, {"stood_up": True, "time_to_stand_s": 6.0 + len(made),
                           "leg_torque_rms_nm": 4.0, "advancement_s": 0.0})

    monkeypatch.setattr(standup_study, "simulate", fake_simulate)
    standup_study.standup_study(tmp_path, conditions=("help", "normal"))
    names = sorted(p.name for p in tmp_path.iterdir())
    assert names == ["standup.csv", "standup.md", "standup_help.png",
                     "standup_normal.png", "standup_summary.png"]
    assert len(made) == 4
