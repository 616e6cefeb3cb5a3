"""`trajadv export` of a stand-up run (model.robot: icub): the CSV's columns are the
documented ones and read back to log.npz's values, the .mat file keeps every field."""

import csv
from pathlib import Path

import numpy as np
import pytest

from trajadv_drake.apps.cli import main
from trajadv_drake.apps.export import columns
from trajadv_drake.robots import icub_whole_body as wb

loadmat = pytest.importorskip("scipy.io", reason="scipy (the export extra) not installed")

SCENARIO = ("duration: 1.5\npsi_dot_upper: 1.0\nmodel: {robot: icub}\n"
            "standup: {start: 0.3, rise_time: 1.0}\n")


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("standup")
    (folder / "s.yaml").write_text(SCENARIO)
    assert main(["run", str(folder / "s.yaml"), "--out", str(folder / "run")]) == 0
    return folder / "run"


def npz(folder: Path) -> dict[str, np.ndarray]:
    with np.load(folder / "log.npz") as data:
        return {name: data[name] for name in data.files}


def test_the_csv_has_the_documented_columns_and_the_logs_values(run_dir, capsys):
    assert main(["export", str(run_dir), "--format", "csv"]) == 0
    assert capsys.readouterr().out.strip() == str(run_dir / "log.csv")
    with open(run_dir / "log.csv", newline="") as f:
        header, *rows = list(csv.reader(f))
    log = npz(run_dir)
    n = len(log["t"])
    assert len(rows) == n == 151
    xyz = ["x", "y", "z"]
    joints = len(wb.ACTUATED)
    wrench = ["fx", "fy", "fz", "tx", "ty", "tz"]
    twist = ["vx", "vy", "vz", "wx", "wy", "wz"]
    hands = [f"{i}_{c}" for i in range(2) for c in wrench]  # left then right
    # Every run's columns (docs/design.md's table), then the stand-up's own, in
    # the log's order; the 6-vectors are the paper's [linear; angular].
    expected = (["t", "psi", "psi_dot", "psi_ddot"] + [f"tau_{i}" for i in range(joints)]
                + [f"wrench_measured_{c}" for c in hands]
                + [f"wrench_applied_{c}" for c in hands]
                + [f"foot_force_{s}_{c}" for s in "lr" for c in ("fx", "fy", "fz")]
                + [f"foot_cop_world_{i}" for i in range(6)]
                + [f"seat_force_{c}" for c in ("fx", "fy", "fz")] + ["contact_depth"]
                + [f"contact_wrenches_{c}_{p}"
                   for c in ("l_sole", "r_sole", "l_thigh", "r_thigh")
                   for p in ("tx", "ty", "tz", "fx", "fy", "fz")]
                + [f"qp_status_{i}" for i in range(2)]
                + [f"seat_release_{i}" for i in range(2)]
                + [f"{name}_{a}" for name in ("x", "x_d", "x_path") for a in xyz]
                + [f"xdot_{c}" for c in twist] + [f"xdot_d_{c}" for c in twist]
                + ["alpha"]
                + [f"correction_{c}" for c in ("ax", "ay", "az", "alphax", "alphay", "alphaz")]
                + ["lyapunov"] + [f"tau_saturated_{i}" for i in range(joints)]
                + ["sensor_valid"]
                + [f"q_{i}" for i in range(7 + joints)] + [f"v_{i}" for i in range(6 + joints)]
                + [f"com_{a}" for a in xyz] + [f"com_d_{a}" for a in xyz]
                + [f"foot_cop_{s}_{a}" for s in "lr" for a in ("x", "y")]
                + [f"sole_xy_{i}_{j}" for i in range(2) for j in range(2)]
                + ["human_power"])
    assert header == expected
    values = np.array([[float(cell) for cell in row] for row in rows])
    column = {name: values[:, k] for k, name in enumerate(header)}
    np.testing.assert_array_equal(column["com_z"], log["com"][:, 2])
    np.testing.assert_array_equal(column["com_d_x"], log["com_d"][:, 0])
    np.testing.assert_array_equal(column["foot_force_r_fz"], log["foot_force"][:, 1, 2])
    np.testing.assert_array_equal(column["seat_force_fz"], log["seat_force"][:, 2])
    # No contact at the first sample: the CoP is NaN there, and read back as NaN.
    assert np.isnan(column["foot_cop_l_x"][0]) and np.isnan(log["foot_cop"][0, 0, 0])
    np.testing.assert_array_equal(column["foot_cop_l_y"], log["foot_cop"][:, 0, 1])
    np.testing.assert_array_equal(column["contact_wrenches_l_thigh_fz"],
                                  log["contact_wrenches"][:, 2 * 6 + 5])
    np.testing.assert_array_equal(column[f"tau_{wb.ACTUATED.index('r_knee')}"],
                                  log["tau"][:, wb.ACTUATED.index("r_knee")])
    np.testing.assert_array_equal(column["q_6"], log["q"][:, 6])  # the base's height
    # Seated (0.1 s to the lean at 0.3 s), the seat carries most of the weight: the
    # columns are the physical ones.
    seated = slice(10, 30)
    assert np.all(column["seat_force_fz"][seated] > 2 * column["foot_force_l_fz"][seated]
                  + column["foot_force_r_fz"][seated])
    # The controller's sole wrench, world z: the sole is flat, so it is the normal,
    # at least f_min.
    assert np.all(column["contact_wrenches_l_sole_fz"][seated] >= 10.0 - 1e-6)
    # Every value is written exactly: all the log's columns, bit for bit.
    for name, array in columns(log):
        np.testing.assert_array_equal(column[name], array, err_msg=name)


def test_the_mat_file_keeps_every_field_and_its_shape(run_dir):
    out = run_dir.parent / "standup.mat"
    assert main(["export", str(run_dir), "--format", "mat", "--out", str(out)]) == 0
    mat = loadmat.loadmat(out)
    log = npz(run_dir)
    assert {k for k in mat if not k.startswith("__")} == set(log) | {"scenario", "summary"}
    for name, array in log.items():
        expected = array.reshape(len(log["t"]), -1) if array.ndim == 1 else array
        assert mat[name].shape == expected.shape, name
        np.testing.assert_array_equal(mat[name], expected, err_msg=name)
    assert mat["foot_cop"].shape == (len(log["t"]), 2, 2)
    assert "model:" in str(mat["scenario"][0]) and "stood_up" in str(mat["summary"][0])
