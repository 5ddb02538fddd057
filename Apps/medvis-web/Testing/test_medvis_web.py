"""medvis-web in a real browser: headless chromium driven by Selenium (ctest MedVis.Web.Browser).

Each module run starts its own launchers on free ports (port 0; the launcher prints the URL)
and shuts them, their session processes and the browsers down in fixture finalizers, also when
a test fails. No sleep is a synchronisation: every wait is WebDriverWait on an explicit
condition (a page text, an image that matches what medvis-render predicts) with a timeout.

Environment (set by ctest): MEDVIS_WEB_DATA (the shared data folder; without its whole-body CT
the CT tests are skipped with a message), MEDVIS_RENDER (the medvis-render executable),
MEDVIS_WEB_BASELINE (Testing/Baseline/MedVisWebScreenshot.png), MEDVIS_WEB_OUTPUT (where the
downloaded screenshot, the page screenshot and the offline images are written).
"""
import base64
import io
import os
import re
import signal
import subprocess
import sys
import threading
import time
import queue
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from PIL import Image
from selenium import webdriver
from selenium.common.exceptions import TimeoutException
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.actions.action_builder import ActionBuilder
from selenium.webdriver.common.actions.mouse_button import MouseButton
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import Select, WebDriverWait

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from medvis_web.remote_area import ROTATE_DEGREES_PER_PIXEL, window_level_after_drag  # noqa: E402

DATA = Path(os.environ.get("MEDVIS_WEB_DATA", HERE.parents[3] / "shared" / "data"))
CT = "ct-wholebody-tcga-thca"
MR = "mr-brain-t1post-btp"
OUTPUT = Path(os.environ.get("MEDVIS_WEB_OUTPUT", "/tmp/medvis-web-test"))
RENDER = os.environ.get("MEDVIS_RENDER", "medvis-render")
BASELINE = Path(os.environ.get(
    "MEDVIS_WEB_BASELINE", HERE.parents[2] / "Testing" / "Baseline" / "MedVisWebScreenshot.png"))
# A fixed browser window: the view area (and so the rendered frame) has the same size each run.
WINDOW = (1100, 800)
# Generous: the machines share two cores among many processes; a render of the CT takes ~1 s.
LOAD_TIMEOUT = 180
FRAME_TIMEOUT = 120
# Streamed JPEG (still quality 92) against the lossless offline PNG of the same view, 8-bit RMSE.
MATCH_RMSE = 4.0


# ---------------------------------------------------------------- processes
def _die_with_parent():
    import ctypes
    ctypes.CDLL("libc.so.6").prctl(1, signal.SIGTERM)


class Launcher:
    """A medvis-web process on a free port; stop() ends it and its sessions."""

    def __init__(self, data):
        env = dict(os.environ)
        env.pop("DISPLAY", None)
        self.proc = subprocess.Popen(
            [sys.executable, "-m", "medvis_web", "--data", str(data), "--port", "0",
             "--idle-timeout", "20"],
            cwd=str(HERE.parent), env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
            text=True, start_new_session=True, preexec_fn=_die_with_parent)
        self.lines = queue.Queue()
        self.log = []
        threading.Thread(target=self._read, daemon=True).start()
        self.url = None
        try:
            while self.url is None:
                line = self.lines.get(timeout=60)
                if line is None:
                    raise RuntimeError("medvis-web exited: " + "".join(self.log))
                m = re.search(r"serving .* at (http://\S+/)", line)
                if m:
                    self.url = m.group(1)
        except BaseException:
            self.stop()
            raise

    def _read(self):
        for line in self.proc.stdout:
            self.log.append(line)
            self.lines.put(line)
        self.lines.put(None)

    def health(self):
        with urllib.request.urlopen(self.url + "healthz", timeout=30) as r:
            return r.read().decode()

    def stop(self):
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGTERM)
            try:
                self.proc.wait(30)
            except subprocess.TimeoutExpired:
                os.killpg(self.proc.pid, signal.SIGKILL)
                self.proc.wait(30)
        return self.proc.returncode


@pytest.fixture(scope="module")
def ct_data():
    if not (DATA / CT).is_dir():
        pytest.skip(f"real DICOM data missing at {DATA} (the shared whole-body CT)")
    return DATA


@pytest.fixture(scope="module")
def launcher(ct_data):
    OUTPUT.mkdir(parents=True, exist_ok=True)
    server = Launcher(ct_data)
    yield server
    code = server.stop()
    # A clean exit on SIGTERM: it stopped its sessions and itself, nothing crashed.
    assert code == 0, "".join(server.log[-40:])


@pytest.fixture(scope="module")
def bad_data(tmp_path_factory):
    """A data folder with a small good volume, corrupt files and symbolic links out."""
    import medvis
    from vtkmodules.vtkIOXML import vtkXMLImageDataWriter
    root = tmp_path_factory.mktemp("medvis-web-data")
    phantom = medvis.vtkMedVisHeadPhantomSource()
    phantom.SetDimensions(32, 32, 32)
    writer = vtkXMLImageDataWriter()
    writer.SetInputConnection(phantom.GetOutputPort())
    writer.SetFileName(str(root / "phantom.vti"))
    assert writer.Write() == 1
    (root / "corrupt.vti").write_bytes(b"<?xml version='1.0'?><VTKFile type='ImageData'>\x00\xff")
    (root / "truncated.mha").write_text(
        "ObjectType = Image\nNDims = 3\nDimSize = 64 64 64\nElementType = MET_SHORT\n"
        "ElementDataFile = LOCAL\n" + "x" * 100)
    (root / "outside.mhd").write_text(
        "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nElementType = MET_UCHAR\n"
        "ElementDataFile = /etc/passwd\n")
    (root / "escape").symlink_to("/etc")
    (root / "escape.nrrd").symlink_to("/etc/passwd")
    return root


@pytest.fixture(scope="module")
def bad_launcher(bad_data):
    server = Launcher(bad_data)
    yield server
    assert server.stop() == 0, "".join(server.log[-40:])


def make_browser(name, window=WINDOW):
    """A headless chromium window that downloads into OUTPUT/downloads-<name>/."""
    downloads = OUTPUT / f"downloads-{name}"
    downloads.mkdir(parents=True, exist_ok=True)
    for old in downloads.iterdir():
        old.unlink()
    options = webdriver.ChromeOptions()
    options.binary_location = os.environ.get("MEDVIS_CHROMIUM", "/usr/bin/chromium")
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                f"--window-size={window[0]},{window[1]}", "--force-device-scale-factor=1",
                "--hide-scrollbars"):
        options.add_argument(arg)
    options.add_experimental_option("prefs", {
        "download.default_directory": str(downloads), "download.prompt_for_download": False})
    # In the sanitizer build this process runs with the sanitizer runtimes preloaded
    # (Testing/sanitizers/host.py); the browser, not ours, gets the preload it had before.
    driver_env = dict(os.environ)
    if "MEDVIS_SANITIZER_HOST_CHILD_LD_PRELOAD" in driver_env:
        child = driver_env.pop("MEDVIS_SANITIZER_HOST_CHILD_LD_PRELOAD")
        if child:
            driver_env["LD_PRELOAD"] = child
        else:
            driver_env.pop("LD_PRELOAD", None)
    driver = webdriver.Chrome(
        service=Service(os.environ.get("MEDVIS_CHROMEDRIVER", "/usr/bin/chromedriver"),
                        env=driver_env),
        options=options)
    try:
        driver.execute_cdp_cmd("Browser.setDownloadBehavior",
                               {"behavior": "allow", "downloadPath": str(downloads)})
    except BaseException:
        driver.quit()
        raise
    driver.downloads = downloads
    return driver


@pytest.fixture(scope="module")
def browsers():
    """Makes headless chromium windows; all of them quit at the end, failed or not."""
    made = []

    def make(name):
        made.append(make_browser(name))
        return made[-1]

    yield make
    for driver in made:
        try:
            driver.quit()
        except Exception:
            pass


# ---------------------------------------------------------------- page helpers
def wait(driver, condition, timeout, what):
    """Polls condition() (WebDriverWait) until it returns something true; fails saying what."""
    last = {}

    def check(_):
        value = condition()
        last["value"] = value
        return value

    try:
        return WebDriverWait(driver, timeout, poll_frequency=0.25).until(check)
    except TimeoutException:
        raise AssertionError(f"timed out after {timeout} s waiting for {what}; "
                             f"last: {last.get('value')!r}") from None


def text(driver, element_id):
    return driver.find_element(By.ID, element_id).text.strip()


def open_page(driver, url):
    driver.get(url)

    def viewer():
        # The launcher's own error page (launcher.py, page(): "The session did not start", too
        # many sessions) ends the wait at once with its text: it will not turn into the viewer.
        if driver.title.startswith("medvis-web: "):
            errors = driver.find_elements(By.ID, "medvis-error")
            raise AssertionError(f"{url} answered {driver.title!r}: "
                                 + (errors[0].text if errors else driver.page_source[:500]))
        return driver.find_elements(By.ID, "medvis-open")

    wait(driver, viewer, LOAD_TIMEOUT, "the page")
    wait(driver, lambda: driver.find_elements(By.CSS_SELECTOR, "#medvis-view img"), LOAD_TIMEOUT,
         "the view's image element")


def open_volume(driver, item_id, expect_error=None):
    field = driver.find_element(By.ID, "medvis-volume-id")
    # Select all and type over it (clear() sets the value behind Vue's back, which restores it).
    field.send_keys(Keys.CONTROL, "a")
    field.send_keys(Keys.DELETE)
    field.send_keys(item_id)
    wait(driver, lambda: field.get_attribute("value") == item_id or field.get_attribute("value"),
         30, "the id in the field")
    assert field.get_attribute("value") == item_id, (field.get_attribute("value"), item_id)
    driver.find_element(By.ID, "medvis-open").click()
    if expect_error:
        # Each message names what was asked for, so an older message cannot satisfy the wait.
        return wait(driver, lambda: expect_error in text(driver, "medvis-error")
                    and Path(item_id).name in text(driver, "medvis-error")
                    and text(driver, "medvis-error"), LOAD_TIMEOUT,
                    f"the message {expect_error!r} for {item_id!r}")
    wait(driver, lambda: text(driver, "medvis-loaded").startswith(Path(item_id).name + ":"),
         LOAD_TIMEOUT, f"{item_id} loaded")
    assert text(driver, "medvis-error") == ""


_GRAB = """
const img = document.querySelector('#medvis-view img');
if (!img || !img.complete || !img.naturalWidth || !img.src) return null;
const c = document.createElement('canvas');
c.width = img.naturalWidth; c.height = img.naturalHeight;
c.getContext('2d').drawImage(img, 0, 0);
return [img.src, c.toDataURL('image/png')];
"""


def displayed(driver):
    """(blob URL, RGB array) of the frame the page shows, or None before the first."""
    got = driver.execute_script(_GRAB)
    if not got:
        return None
    data = base64.b64decode(got[1].split(",", 1)[1])
    return got[0], np.asarray(Image.open(io.BytesIO(data)).convert("RGB"))


def first_picture(driver, what):
    """Waits for a frame that is not black and returns (blob URL, RGB array).

    The view streams the empty scene (black) from the page's start and keeps showing it
    until a volume's first frame replaces it, a moment after the volume has loaded; in a
    busy suite a test can look before that. A mapper that draws nothing still fails here,
    after the timeout."""
    def picture():
        got = displayed(driver)
        return got if got is not None and got[1].max() > 0 else None

    return wait(driver, picture, FRAME_TIMEOUT, f"{what} (a frame that is not black)")


def rmse(a, b):
    if a is None or b is None or a.shape != b.shape:
        return float("inf")
    return float(np.sqrt(np.mean((a.astype(np.float64) - b.astype(np.float64)) ** 2)))


def wait_for_match(driver, expected, what, bound=MATCH_RMSE):
    """Waits until the page shows a frame within `bound` of `expected`; returns it."""
    state = {}

    def matches():
        got = displayed(driver)
        if got is None:
            return False
        state["rmse"] = rmse(got[1], expected)
        state["frame"] = text(driver, "medvis-frame")
        return [got[1]] if state["rmse"] <= bound else False

    try:
        return WebDriverWait(driver, FRAME_TIMEOUT, poll_frequency=0.25).until(
            lambda _: matches())[0]
    except TimeoutException:
        raise AssertionError(f"the page never showed {what}: last RMSE {state.get('rmse')} "
                             f"(bound {bound}), {state.get('frame')}") from None


_OFFLINE = {}


def offline(name, size, *options):
    """medvis-render's image of the CT with the same view: the prediction.

    Rendered once per (name, size, options) in a run: two tests compare with the first view, and
    each medvis-render run reads the whole CT again (seconds of the suite's CI time)."""
    key = (name, tuple(size), options)
    if key not in _OFFLINE:
        _OFFLINE[key] = _render_offline(name, size, *options)
    return _OFFLINE[key].copy()


def _render_offline(name, size, *options):
    out = OUTPUT / f"offline-{name}.png"
    env = dict(os.environ)
    env.pop("DISPLAY", None)
    result = subprocess.run(
        [RENDER, str(DATA / CT), "--size", f"{size[0]}x{size[1]}", "--quiet", "-o", str(out),
         *options], env=env, capture_output=True, text=True, timeout=600)
    assert result.returncode == 0, result.stderr
    return np.asarray(Image.open(out).convert("RGB"))


def drag(driver, dx, dy, button=MouseButton.LEFT, steps=4):
    """Presses `button` in the view's centre, moves by (dx, dy) screen pixels, releases."""
    view = driver.find_element(By.ID, "medvis-view")
    ActionChains(driver).move_to_element(view).perform()
    builder = ActionBuilder(driver, duration=50)
    builder.pointer_action.pointer_down(button=button)
    for i in range(steps):
        builder.pointer_action.move_by(int(dx / steps), int(dy / steps))
    builder.pointer_action.pointer_up(button=button)
    builder.perform()


def wl(driver):
    m = re.match(r"W (\S+) L (\S+)", text(driver, "medvis-wl"))
    return float(m.group(1)), float(m.group(2))


# ---------------------------------------------------------------- the tests
@pytest.fixture(scope="module")
def ct_page(launcher, browsers):
    driver = browsers("ct")
    open_page(driver, launcher.url)
    assert driver.find_element(By.ID, "medvis-volume").tag_name == "select"
    ids = [o.get_attribute("value") for o in Select(driver.find_element(By.ID, "medvis-volume")).options]
    assert CT in ids and MR in ids, ids
    open_volume(driver, CT)
    # The progress bar ran up to the end while the series loaded (it is hidden now).
    wait(driver, lambda: driver.find_element(By.ID, "medvis-progress").get_attribute(
        "aria-valuenow") == "100", 60, "the progress bar at 100%")
    return driver


def test_first_frame_is_the_offline_render(ct_page):
    driver = ct_page
    src, first = first_picture(driver, "the CT's first frame")
    size = (first.shape[1], first.shape[0])
    assert size[0] >= 400 and size[1] >= 300, size
    w, l = wl(driver)
    assert (w, l) == (1400.0, 600.0), "CT-Bone's window is the CT's default preset"
    wait_for_match(driver, offline("first", size), "medvis-render's image of the first view")
    assert re.match(r"still frame \d+ ms", text(driver, "medvis-frame")), text(driver, "medvis-frame")
    assert re.search(r"streamed \d+ frames, last [\d.]+ KiB \(image/jpeg\)",
                     text(driver, "medvis-stream"))


def test_window_level_drag_matches_offline(ct_page):
    driver = ct_page
    first = first_picture(driver, "the CT's frame")[1]
    size = (first.shape[1], first.shape[0])
    w0, l0 = wl(driver)
    m = re.search(r"values (\S+)\.\.(\S+)$", text(driver, "medvis-loaded"))
    data_range = (float(m.group(1)), float(m.group(2)))
    # Right-drag 60 px right and 20 px up (vtk-js's y is up: the level goes up), as the Qt
    # viewer's rule predicts.
    drag(driver, 60, -20, button=MouseButton.RIGHT)
    predicted = window_level_after_drag(data_range, size, w0, l0, 60, 20)
    predicted = (round(predicted[0], 1), round(predicted[1], 1))
    wait(driver, lambda: wl(driver) == predicted, FRAME_TIMEOUT,
         f"the window/level {predicted} (from {w0}, {l0})")
    w1, l1 = predicted
    old = offline("first", size)
    new = offline("wl", size, "--window-level", f"{w1},{l1}")
    # Different enough that a frame cannot match both the old and the new window.
    assert rmse(old, new) > 2 * MATCH_RMSE, "the drag must change the picture measurably"
    shown = wait_for_match(driver, new, f"the window W {w1} L {l1} (medvis-render)")
    assert rmse(shown, old) > MATCH_RMSE


def test_rotate_and_clip_plane(ct_page):
    driver = ct_page
    first = first_picture(driver, "the CT's frame")[1]
    size = (first.shape[1], first.shape[0])
    w, l = wl(driver)
    drag(driver, 100, 0, button=MouseButton.LEFT)
    azimuth = -100 * ROTATE_DEGREES_PER_PIXEL
    rotated = offline("rotated", size, "--window-level", f"{w},{l}", "--azimuth", f"{azimuth}")
    wait_for_match(driver, rotated, f"the view rotated by {azimuth} degrees (medvis-render)")

    # A sagittal plane (normal +x: the patient's left half is kept) through the middle.
    Select(driver.find_element(By.ID, "medvis-clip-axis")).select_by_value("x")
    driver.find_element(By.ID, "medvis-clip").click()
    clip_text = wait(driver, lambda: re.match(
        r"plane through \((\S+), (\S+), (\S+)\) mm, normal \((\S+), (\S+), (\S+)\), keep",
        text(driver, "medvis-clip-text")), 60, "the clip plane's description")
    plane = ",".join(clip_text.groups())
    clipped = offline("clip-keep", size, "--window-level", f"{w},{l}", "--azimuth",
                      f"{azimuth}", "--clip", plane)
    assert rmse(clipped, rotated) > 2 * MATCH_RMSE
    wait_for_match(driver, clipped, "the clip plane, keep (medvis-render --clip)")

    Select(driver.find_element(By.ID, "medvis-clip-mode")).select_by_value("cut-away")
    cut = offline("clip-cut", size, "--window-level", f"{w},{l}", "--azimuth", f"{azimuth}",
                  "--clip", plane, "--cut-away")
    assert rmse(cut, clipped) > 2 * MATCH_RMSE
    wait_for_match(driver, cut, "the clip plane, cut away (medvis-render --cut-away)")


def test_screenshot_download_matches_baseline(ct_page):
    driver = ct_page
    for old in driver.downloads.iterdir():
        old.unlink()
    driver.find_element(By.ID, "medvis-screenshot").click()
    target = driver.downloads / "medvis-web.png"
    wait(driver, lambda: target.is_file() and not list(driver.downloads.glob("*.crdownload"))
         and target.stat().st_size > 0, 120, "the downloaded screenshot")
    shot = np.asarray(Image.open(target).convert("RGB"))
    shown = wait(driver, lambda: displayed(driver), FRAME_TIMEOUT, "a frame")[1]
    assert shot.shape == shown.shape
    # The page for the README (what a user sees at this point).
    driver.save_screenshot(str(OUTPUT / "medvis-web-page.png"))
    (OUTPUT / "MedVisWebScreenshot.png").write_bytes(target.read_bytes())
    assert BASELINE.is_file(), f"no baseline {BASELINE}: copy {OUTPUT / 'MedVisWebScreenshot.png'}"
    baseline = np.asarray(Image.open(BASELINE).convert("RGB"))
    assert shot.shape == baseline.shape, (shot.shape, baseline.shape)
    error = np.abs(shot.astype(int) - baseline.astype(int))
    # Lossless PNG of the still frame: the same renderer on the same Mesa gives the same pixels.
    assert rmse(shot, baseline) <= 1.0 and np.percentile(error, 99.9) <= 16, \
        (rmse(shot, baseline), error.max())
    # And the streamed JPEG is that frame, and the frame is medvis-render's of the same view
    # (the last one test_rotate_and_clip_plane asked for: rotated, clipped, cut away).
    assert rmse(shown, shot) <= MATCH_RMSE
    cut = OUTPUT / "offline-clip-cut.png"
    if cut.is_file():
        assert rmse(shot, np.asarray(Image.open(cut).convert("RGB"))) <= 1.0


def test_two_sessions_are_independent(ct_page, launcher, browsers):
    a = ct_page
    # A's last still frame, once no newer frame follows it (a still frame may still be on its
    # way after the previous test's last interaction).
    def settled():
        if not text(a, "medvis-frame").startswith("still frame"):
            return None
        first = displayed(a)
        time.sleep(1.0)
        again = displayed(a)
        return again if first is not None and again is not None and first[0] == again[0] else None

    before = wait(a, settled, FRAME_TIMEOUT, "a settled still frame in A")
    a_wl, a_blend = text(a, "medvis-wl"), Select(a.find_element(By.ID, "medvis-blend")).first_selected_option.text
    b = browsers("second")
    open_page(b, launcher.url)
    assert b.current_url != a.current_url, "each page gets its own session"
    open_volume(b, MR)
    first_picture(b, "B's first frame")
    Select(b.find_element(By.ID, "medvis-blend")).select_by_value("mip")
    wait(b, lambda: "still" in text(b, "medvis-frame") and
         Select(b.find_element(By.ID, "medvis-blend")).first_selected_option.text == "mip",
         FRAME_TIMEOUT, "B in MIP")
    b_wl = text(b, "medvis-wl")
    drag(b, 0, -40, button=MouseButton.RIGHT)
    wait(b, lambda: text(b, "medvis-wl") != b_wl, 60, "B's new window")
    # A did not move: same volume, window, blend mode and the very same frame.
    assert text(a, "medvis-loaded").startswith(CT + ":")
    assert text(b, "medvis-loaded").startswith(MR + ":")
    assert text(a, "medvis-wl") == a_wl
    assert Select(a.find_element(By.ID, "medvis-blend")).first_selected_option.text == a_blend
    now = displayed(a)
    assert now[0] == before[0] and rmse(now[1], before[1]) == 0.0
    assert "2 sessions" in launcher.health()


def test_bad_inputs_give_messages_not_crashes(bad_launcher, bad_data, browsers):
    driver = browsers("bad")
    open_page(driver, bad_launcher.url)
    ids = [o.get_attribute("value") for o in Select(driver.find_element(By.ID, "medvis-volume")).options]
    assert "phantom.vti" in ids and "corrupt.vti" in ids
    assert not any(i.startswith("escape") for i in ids), ids
    cases = {
        "../../etc": "leaves the data folder",
        "../../etc/passwd": "leaves the data folder",
        "/etc/passwd": "absolute paths are not allowed",
        "escape": "points outside the data folder",
        "escape.nrrd": "points outside the data folder",
        "escape/passwd": "points outside the data folder",
        "outside.mhd": "its data file '/etc/passwd' is outside the data folder",
        "no-such-series": "unknown volume id",
        "corrupt.vti": "could not read a volume from corrupt.vti",
        "truncated.mha": "could not read a volume from truncated.mha",
    }
    for item_id, message in cases.items():
        open_volume(driver, item_id, expect_error=message)
        assert text(driver, "medvis-loaded") == ""
    # The session is alive and still opens a good volume; the launcher answers.
    open_volume(driver, "phantom.vti")
    # Only the empty scene was shown before: the phantom's frame must replace it.
    first_picture(driver, "the phantom's frame")
    assert "sessions" in bad_launcher.health()
