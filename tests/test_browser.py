"""``trajadv live`` and the recordings, in a real headless Chromium.

Skipped only where Debian's ``chromium`` and ``chromedriver`` are not
installed (``.ci/run`` installs them). Screenshots go to the test's
temporary folder. Nothing here races the page against the clock: the
pushes test steps its session's simulated time itself (real-time rate 0),
and every look at the page is polled until it holds or a minute passes.
"""

import io
import re
import shutil
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")
CHROMEDRIVER = shutil.which("chromedriver")
pytestmark = pytest.mark.skipif(
    not (CHROMIUM and CHROMEDRIVER),
    reason="chromium and chromedriver not found (apt-get install chromium chromium-driver)")

from trajadv_drake.apps.cli import main  # noqa: E402
from trajadv_drake.apps.live import LEAD_DISPLAY, LiveSession  # noqa: E402
from trajadv_drake.apps.live_controls import (  # noqa: E402
    HELP_BUTTON,
    PUSH_BUTTON,
    PUSH_DURATION,
    RESEAT_BUTTON,
)
from trajadv_drake.robots.icub_leg import make_leg_plant  # noqa: E402
from trajadv_drake.runs.run_log import RunLog  # noqa: E402
from trajadv_drake.runs.scenario import ReferenceConfig, Scenario, load_scenario  # noqa: E402
from trajadv_drake.studies.reproduction import ADVANCES_S, PSI_EQUALS_T  # noqa: E402
from trajadv_drake.world.scene import new_meshcat  # noqa: E402

# Wall-clock limits only, never a race: of any wait on the page, and of one
# command to it (a loaded machine's software renderer keeps the page busy).
WAIT_S = 180.0
COMMAND_S = 600.0
SETTLE_S = 0.3  # s of simulated time after a push ends before psi is read
INTERACTION = ("force", "correction", "x_d_psi", "x_d_t")


def leg_links() -> set[str]:
    """The leg's bodies that carry illustration geometry (all meshes in models/)."""
    plant = make_leg_plant()
    return {plant.get_body(i).name() for i in plant.GetBodyIndices(
        plant.GetModelInstanceByName("icub_right_leg"))
        if plant.GetVisualGeometriesForBody(plant.get_body(i))}


@pytest.fixture(scope="module")
def browser():
    from selenium import webdriver
    from selenium.webdriver.chrome.options import Options
    from selenium.webdriver.chrome.service import Service

    options = Options()
    options.binary_location = CHROMIUM
    # No name resolves but localhost: a page that fetched anything from the
    # network would fail here.
    for argument in ("--headless=new", "--no-sandbox", "--window-size=640,480",
                     "--enable-unsafe-swiftshader", "--disable-dev-shm-usage",
                     "--host-resolver-rules=MAP * ~NOTFOUND, EXCLUDE localhost"):
        options.add_argument(argument)
    driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
    driver.command_executor.client_config.timeout = COMMAND_S
    driver.set_script_timeout(WAIT_S)
    yield driver
    driver.quit()


def wait_for(condition, what: str, timeout: float = WAIT_S):
    end = time.monotonic() + timeout
    while time.monotonic() < end:
        value = condition()
        if value:
            return value
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}")


def scene_children(driver, *path) -> set[str]:
    """The names under ``path`` in the page's Meshcat scene tree (empty if none)."""
    return set(driver.execute_script(
        "let node = viewer.scene_tree;"
        "for (const name of arguments) {"
        "  node = node.children[name]; if (node === undefined) return [];"
        "}"
        "return Object.keys(node.children);", *path))


def red_fraction(png_path) -> float:
    """The fraction of iCub's red (r > 0.4, g and b < 0.25) in a screenshot."""
    from matplotlib.image import imread

    image = imread(png_path)[..., :3]
    red = (image[..., 0] > 0.4) & (image[..., 1] < 0.25) & (image[..., 2] < 0.25)
    return float(red.mean())


def assert_shows_the_leg(driver, png_path):
    """The scene holds every link and the interaction; a frame shows red.

    The frame is polled: the page draws the meshes some frames after they
    reach its scene tree, later on a loaded machine.
    """
    links = leg_links()
    wait_for(lambda: scene_children(driver, "drake", "illustration",
                                    "icub_right_leg") >= links, "the leg's links")
    wait_for(lambda: scene_children(driver, "trajadv") >= set(INTERACTION),
             "the arrows and markers")

    def drawn():
        driver.save_screenshot(str(png_path))
        return red_fraction(png_path) > 0.005

    # The background's gradient alone has no red; iCub's shells cover part
    # of the frame.
    wait_for(drawn, f"the leg's red shells in a frame ({png_path})")
    from matplotlib.image import imread

    assert imread(png_path)[..., :3].std() > 0.05  # not blank


def start_cli_live():
    live = subprocess.Popen(
        [sys.executable, "-m", "trajadv_drake", "live", "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = live.stdout.readline()
    match = re.search(r"open (http://localhost:\d+) ", line)
    assert match, (line, live.stderr.read() if live.poll() is not None else "")
    return live, match.group(1)


def test_live_serves_the_leg_and_stops_on_ctrl_c(browser, tmp_path):
    live, url = start_cli_live()
    try:
        browser.get(url)
        assert_shows_the_leg(browser, tmp_path / "live.png")
    finally:
        live.send_signal(signal.SIGINT)
        out, err = live.communicate(timeout=WAIT_S)
    assert live.returncode == 130, err
    # At real-time rate 1 a loaded machine falls behind, and says so: any
    # number of those lines, then the stop's.
    *behind, line = err.strip().splitlines()
    for warning in behind:
        assert re.fullmatch(r"trajadv live: behind real time: rate \d\.\d\d over "
                            r"the last \d+\.\d s \(t = \d+\.\d s\)", warning), err
    assert re.fullmatch(r"trajadv live: stopped at t = \d+\.\d\d s, "
                        r"psi - t = [+-]0\.000 s", line), err


def page_control(driver, label: str, kind: str):
    from selenium.webdriver.common.by import By

    return driver.find_element(By.XPATH, (
        f"//li[contains(@class, '{kind}')]"
        f"[.//span[@class='property-name' and text()='{label}']]"))


def set_page_slider(driver, label: str, value: float):
    """Sets the page's slider as dragging it does (its change callback runs)."""
    driver.execute_script(
        "viewer.gui_controllers[arguments[0]].setValue(arguments[1])",
        label, value)


def click_push(driver, session: LiveSession, report):
    """Clicks Push in the page and takes it at the session's time, which
    stands still until the click arrives; returns its start and force."""
    count = len(session.page_pushes)
    page_control(driver, PUSH_BUTTON, "function").click()
    wait_for(lambda: session.read_page(report=report), "the push to reach the loop")
    assert len(session.page_pushes) == count + 1  # one click, one push
    return session.page_pushes[-1]


def test_push_from_the_page_advances_psi_only_when_helpful(browser, tmp_path):
    from selenium.webdriver.common.by import By

    # x_d = c + A sin(2 pi f psi) moves in +x while psi < 1 / (4 f) = 10 s
    # at f = 0.025 Hz. The session is stepped here, in the thread that made
    # its Meshcat, by given simulated times: the pushes start at 1 s and at
    # 2.05 s whatever the page's delay.
    session = LiveSession(Scenario(reference=ReferenceConfig(frequency=0.025)),
                          new_meshcat(0), realtime_rate=0.0)
    report = io.StringIO()
    browser.get(session.meshcat.web_url())
    wait_for(lambda: scene_children(browser, "drake", "illustration"), "the leg")
    # The leg's 170k triangles, drawn by a software renderer 30 times a
    # second, delay every command to the page; this test is about the
    # controls, so the leg is hidden.
    browser.execute_script(
        "viewer.scene_tree.find(['drake']).set_property('visible', false)")
    browser.find_element(By.CSS_SELECTOR, ".dg.main .close-button").click()
    set_page_slider(browser, "fx (N)", -10.0)
    session.advance(1.0, report=report)
    assert session.latest[0] == 1.0

    start, force = click_push(browser, session, report)
    assert (start, force) == (1.0, [-10.0, 0.0, 0.0])  # the page's slider
    session.advance(PUSH_DURATION + SETTLE_S, report=report)
    t, psi = session.latest
    # Against the motion: agnostic, rejected, psi = t (a float sum of h's).
    assert t == pytest.approx(start + PUSH_DURATION + SETTLE_S, abs=1e-12)
    assert abs(psi - t) < PSI_EQUALS_T

    set_page_slider(browser, "fx (N)", +10.0)
    start, force = click_push(browser, session, report)
    assert (start, force) == (t, [10.0, 0.0, 0.0])
    session.advance(PUSH_DURATION + SETTLE_S, report=report)
    browser.save_screenshot(str(tmp_path / "live_push.png"))
    t, psi = session.latest
    lead = psi - t
    # Along the motion (+x at t = 2 s): assistive; the reproduction's bound
    # for "advances".
    assert lead > ADVANCES_S
    # The page shows the lead (psi_dot = 1 after the push: it stays).
    wait_for(lambda: abs(float(browser.execute_script(
        "return viewer.gui_controllers[arguments[0]].getValue()",
        LEAD_DISPLAY)) - lead) < 1.5e-3, "the page's psi - t")
    assert report.getvalue().splitlines() == [
        "trajadv live: push [-10, 0, 0] N from t = 1.00 s",
        f"trajadv live: push [10, 0, 0] N from t = {start:.2f} s"]


# A compressed stand-up (the lean at 0.3 s): unhelped it stands at about 2.3 s.
STANDUP = ("psi_dot_upper: 2.5\nmodel: {robot: icub}\n"
           "standup: {start: 0.3, rise_time: 2.2}\n")
RISE_S = 2.6  # s of simulated time per rise
HELP_AT = 0.3  # s into the rise: the lean


def click_button(driver, session: LiveSession, label: str, report) -> None:
    """Clicks the page's button ``label`` and takes it at the session's time,
    which stands still until the click arrives."""
    page_control(driver, label, "function").click()
    wait_for(lambda: session.read_page(report=report), f"the {label!r} click in the loop")


def drawn_com(driver) -> list[float]:
    """Where the page draws the stand-up's CoM (world, Meshcat's z up; Drake's
    relative paths are under ``/drake``)."""
    return driver.execute_script(
        "const o = viewer.scene_tree.find(['drake', 'standup', 'com']).object;"
        "o.updateMatrixWorld(true);"
        "const p = viewer.scene_tree.object.worldToLocal("
        "  o.getWorldPosition(o.position.clone()));"
        "return [p.x, p.y, p.z];")


def stood_at(events) -> float:
    (t,) = [t for t, what in events if what.startswith("standing")]
    return t


def test_standup_reseats_and_a_help_click_stands_sooner(browser, tmp_path):
    from selenium.webdriver.common.by import By

    # Rise 1 alone; "Sit down and stand up again"; rise 2 with a Help click at
    # the lean. Each rise's time runs from its own start (t = 0 on the reseat).
    session = LiveSession(load_scenario(data=STANDUP), new_meshcat(0), realtime_rate=0.0)
    report = io.StringIO()
    browser.get(session.meshcat.web_url())
    wait_for(lambda: scene_children(browser, "drake", "illustration"), "the robot")
    # Hidden as the leg is in the pushes test: the controls are what is tested.
    browser.execute_script(
        "viewer.scene_tree.find(['drake']).set_property('visible', false)")
    browser.find_element(By.CSS_SELECTOR, ".dg.main .close-button").click()
    com = session.loop.system("com_visualizer")
    seated = com.positions(com.GetMyContextFromRoot(session.context))["com"]
    session.advance(RISE_S, report=report)
    alone = stood_at(session.events)
    wait_for(lambda: np.linalg.norm(np.subtract(drawn_com(browser), seated)) > 0.05,
             "the CoM drawn standing")
    click_button(browser, session, RESEAT_BUTTON, report)
    assert session.latest == (0.0, 0.0) and len(session.rises) == 2 and session.events == []
    # The page draws the robot's CoM seated again.
    wait_for(lambda: np.allclose(drawn_com(browser), seated, atol=1e-6),
             "the CoM drawn seated again")
    session.advance(HELP_AT, report=report)
    click_button(browser, session, HELP_BUTTON, report)
    session.advance(RISE_S - HELP_AT, report=report)
    browser.save_screenshot(str(tmp_path / "live_reseat.png"))
    helped = stood_at(session.events)
    assert helped < alone - 0.1, (alone, helped)
    lines = report.getvalue().splitlines()
    assert lines[2] == "trajadv live: rise 2: seated again, the stand-up restarts at t = 0.00 s"
    assert lines[3].startswith("trajadv live: help pull [20, 0, 20] N on the hands from t = ")
    assert [line.split(" at t = ")[0] for line in lines[4:]] == [
        "trajadv live: rise 2: seat release",
        "trajadv live: rise 2: standing (the CoM within 10 mm of the standing CoM)"]


def test_recording_opens_from_a_file_with_the_leg_and_the_push(browser, tmp_path):
    scenario = tmp_path / "push.yaml"
    scenario.write_text("duration: 2.0\nwrenches: [{start: 0.5, duration: 0.75, "
                        "wrench: [10, 0, 0, 0, 0, 0]}]\n")
    out = tmp_path / "out"
    assert main(["run", str(scenario), "--out", str(out), "--html"]) == 0
    page = out / "recording.html"
    text = page.read_text()
    # Self-contained: no script or stylesheet comes from elsewhere.
    assert not re.search(r"<(script|link)[^>]+(src|href)=", text)
    browser.get(page.as_uri())
    assert_shows_the_leg(browser, tmp_path / "recording.png")
    # One frame per 3 control periods, up to the last sample at 2.0 s.
    duration = browser.execute_script("return viewer.animator.duration")
    assert duration == pytest.approx(2.0, abs=0.04)

    def force_arrow_at(t):
        return browser.execute_script(
            "viewer.animator.pause(); viewer.animator.seek(arguments[0]);"
            "return viewer.scene_tree.children['trajadv'].children['force']"
            ".object.visible;", t)

    assert not force_arrow_at(0.3)  # before the push
    assert force_arrow_at(0.9)  # at its peak
    browser.save_screenshot(str(tmp_path / "recording_push.png"))

    # After the push the two markers are where the path is at psi and at t:
    # x_d(psi) from the log, x_d(t) = c + A sin(2 pi f t) e_x about the
    # path's centre (x_d(0)).
    log = RunLog.load(out)
    k = int(np.flatnonzero(np.isclose(log["t"], 1.89))[0])
    assert not force_arrow_at(1.89)
    shown = {name: browser.execute_script(
        "const o = viewer.scene_tree.children['trajadv'].children[arguments[0]]"
        ".object; o.updateMatrixWorld(true);"
        "const p = viewer.scene_tree.object.worldToLocal("
        "  o.getWorldPosition(o.position.clone()));"  # in Meshcat's z-up world
        "return [p.x, p.y, p.z];",
        name) for name in ("x_d_psi", "x_d_t")}
    r = log.scenario.reference
    x_d_t = log["x_d"][0] + [r.amplitude * np.sin(2 * np.pi * r.frequency * 1.89), 0, 0]
    # Meshcat's animation stores single-precision floats: 1e-6 m.
    np.testing.assert_allclose(shown["x_d_psi"], log["x_d"][k], atol=1e-6)
    np.testing.assert_allclose(shown["x_d_t"], x_d_t, atol=1e-6)
    # psi leads t by over a second there; the two markers are 2.8 mm apart
    # (x_d(psi) is past the path's +x end, 2.5 s, and on its way back).
    assert log["psi"][k] - log["t"][k] > 1.0
    assert np.linalg.norm(np.subtract(shown["x_d_psi"], shown["x_d_t"])) > 2e-3
