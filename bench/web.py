"""medvis-web in headless chromium on the shared whole-body CT: page load to first frame,
frames per second while dragging (the mapper's interactive level of detail) in a 1024x768 view,
bytes per streamed frame, and the session process's CPU time per frame (getrusage-like, from
/proc: includes llvmpipe's threads; wall-clock rates on a shared machine are noisy).

    bench/web.sh            (the venv's python, the build's medvis package; writes
                             bench/results/web.md)
Uses the browser test's helpers (Apps/medvis-web/Testing/test_medvis_web.py): the same launcher,
browser and page conditions.
"""
import os
import re
import sys
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent / "Apps" / "medvis-web" / "Testing"))
import test_medvis_web as web  # noqa: E402
from selenium.webdriver.common.action_chains import ActionChains  # noqa: E402
from selenium.webdriver.common.actions.action_builder import ActionBuilder  # noqa: E402
from selenium.webdriver.common.actions.mouse_button import MouseButton  # noqa: E402
from selenium.webdriver.common.by import By  # noqa: E402

VIEW = (1024, 768)
DRAG_MOVES = int(os.environ.get("DRAG_MOVES", "120"))
MOVE_MS = int(os.environ.get("MOVE_MS", "40"))


def cpu_seconds(pid):
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def session_pid():
    """The session process serving `port` (its command line names medvis_web.session)."""
    for proc in Path("/proc").iterdir():
        if not proc.name.isdigit():
            continue
        try:
            cmd = (proc / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"medvis_web.session" in cmd:
            # Its listening socket: match the port through /proc/<pid>/net is per namespace, so
            # take the newest session (the bench starts exactly one).
            yield int(proc.name)


def counters(driver):
    """(frames streamed, bytes streamed, bytes of the last frame, frames rendered)."""
    return tuple(int(float(driver.find_element(By.ID, f"medvis-{k}").get_attribute("textContent")
                           or 0))
                 for k in ("stream_frames", "stream_bytes", "stream_last_bytes", "frame_count"))


def main():
    data = web.DATA
    if not (data / web.CT).is_dir():
        sys.exit(f"no CT at {data / web.CT}")
    web.OUTPUT.mkdir(parents=True, exist_ok=True)
    launcher = web.Launcher(data)
    driver = None
    rows = []
    try:
        driver = web.make_browser("bench", window=(VIEW[0] + 400, VIEW[1] + 200))
        started = time.perf_counter()
        web.open_page(driver, launcher.url)
        page_ready = time.perf_counter() - started
        view = driver.find_element(By.ID, "medvis-view")
        # Size the window so that the view is exactly VIEW (the drawer and bar stay as they are).
        size = driver.get_window_size()
        driver.set_window_size(size["width"] + VIEW[0] - view.size["width"],
                               size["height"] + VIEW[1] - view.size["height"])
        web.wait(driver, lambda: (view.size["width"], view.size["height"]) == VIEW, 60,
                 f"a {VIEW[0]}x{VIEW[1]} view")
        clicked = time.perf_counter()
        web.open_volume(driver, web.CT)
        web.wait(driver, lambda: web.displayed(driver), web.FRAME_TIMEOUT, "the CT")
        first = time.perf_counter()
        web.wait(driver, lambda: web.text(driver, "medvis-frame").startswith("still")
                 and f"{VIEW[0]}x{VIEW[1]}" in web.text(driver, "medvis-frame"), 120,
                 "a still 1024x768 frame")
        still_text = web.text(driver, "medvis-frame")
        frames0, bytes0, still_bytes, renders0 = counters(driver)
        pid = max(session_pid())
        # A rotating drag: DRAG_MOVES moves of 4 px, MOVE_MS apart, the button held throughout.
        ActionChains(driver).move_to_element(view).perform()
        cpu0, t0 = cpu_seconds(pid), time.perf_counter()
        builder = ActionBuilder(driver, duration=MOVE_MS)
        builder.pointer_action.pointer_down(button=MouseButton.LEFT)
        for i in range(DRAG_MOVES):
            builder.pointer_action.move_by(4 if (i // 30) % 2 == 0 else -4, 0)
        builder.perform()
        t1, cpu1 = time.perf_counter(), cpu_seconds(pid)
        frames1, bytes1, _, renders1 = counters(driver)
        drag_text = web.text(driver, "medvis-frame")
        builder = ActionBuilder(driver)
        builder.pointer_action.pointer_up(button=MouseButton.LEFT)
        builder.perform()
        web.wait(driver, lambda: web.text(driver, "medvis-frame").startswith("still"), 120,
                 "the still frame after the release")
        n, renders = frames1 - frames0, renders1 - renders0
        rows.append(("page load (GET / to the page: session start, trame client)",
                     f"{page_ready:.2f} s"))
        rows.append(("Open clicked to first CT frame shown (DICOM read, upload, shaders, "
                     "first render, JPEG, stream)", f"{first - clicked:.2f} s"))
        rows.append(("page load to first CT frame", f"{first - started:.2f} s"))
        rows.append(("still frame (page readout)", still_text))
        rows.append(("still frame, JPEG q92", f"{still_bytes / 1024:.1f} KiB"))
        rows.append((f"drag ({DRAG_MOVES} moves of 4 px, {MOVE_MS} ms apart, {t1 - t0:.2f} s)",
                     f"{renders} distinct frames rendered and streamed: {renders / (t1 - t0):.2f} "
                     f"fps ({n} pushes: trame-rca re-sends a frame at still quality when the "
                     "mouse pauses)"))
        rows.append(("drag: bytes per streamed frame (interactive JPEG q60, some still q92)",
                     f"{(bytes1 - bytes0) / max(n, 1) / 1024:.1f} KiB"))
        rows.append(("drag: session CPU time per render (render, read back, JPEG; includes "
                     "llvmpipe's threads)", f"{1000 * (cpu1 - cpu0) / max(renders, 1):.0f} ms"))
        rows.append(("last interactive frame (page readout)", drag_text))
    finally:
        if driver is not None:
            driver.quit()
        launcher.stop()
    out = HERE / "results" / "web.md"
    lines = [f"# medvis-web (bench/web.py), {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}",
             "",
             f"Headless chromium, view {VIEW[0]}x{VIEW[1]}, the whole-body CT (512x512x269), "
             "CT-Bone, composite; llvmpipe on "
             f"{os.cpu_count()} cores shared with other work (load average at the end "
             f"{os.getloadavg()[0]:.1f}): wall-clock numbers are noisy, the CPU time per frame "
             "less so. The drag's rate is wall-clock: the browser, the websocket round trips "
             "(one render at a time) and this process's share of a loaded CPU; the session's "
             "CPU time per render is what a frame costs.", "", "| what | measured |", "|---|---|"]
    lines += [f"| {a} | {b} |" for a, b in rows]
    out.write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
