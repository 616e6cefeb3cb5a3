"""``trajadv live`` without a browser: its messages and its bad input."""

from trajadv_drake.apps.cli import main
from trajadv_drake.apps.live import pace_warning
from trajadv_drake.world.scene import new_meshcat


def test_pace_warning_names_the_rate():
    # 1 s simulated over 2 s of wall time: half real time.
    assert pace_warning(12.0, 5.0, since=(10.0, 4.0)) == (
        "trajadv live: behind real time: rate 0.50 over the last 2.0 s "
        "(t = 5.0 s)")
    assert pace_warning(12.0, 5.85, since=(10.0, 4.0)) is None  # 0.925


def test_bad_port_is_one_line_naming_it(capsys):
    assert main(["live", "--port", "80"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("trajadv live: error: --port 80: ")


def test_port_in_use_is_one_line_naming_it(capsys):
    taken = new_meshcat(0)
    assert main(["live", "--port", str(taken.port())]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith(f"trajadv live: error: --port {taken.port()}: "), line


def test_a_reference_out_of_reach_is_refused_before_going_live(tmp_path, capsys):
    (tmp_path / "s.yaml").write_text("reference: {amplitude: 0.5}\n")
    assert main(["live", str(tmp_path / "s.yaml"), "--port", "0"]) == 2
    (line,) = capsys.readouterr().err.strip().splitlines()
    assert line.startswith("trajadv live: error: reference.amplitude: ")
