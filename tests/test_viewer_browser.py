"""The viewer in a real browser: Debian's chromium, headless, driven by playwright.

Skipped (with the reason) when ``/usr/bin/chromium`` or the ``playwright`` package is missing;
CI installs both (``apt-get install -y chromium``, ``pip install playwright`` — never
``playwright install``). Set ``MULTIPIH_ARTIFACTS=DIR`` to keep the screenshot and render.
"""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any
from urllib.parse import urlparse

import numpy as np
import pytest

from tests.test_viewer import (  # noqa: F401  (the session fixtures)
    monitor_episodes,
    monitor_run_frames,
    viewer_episodes,
)

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
]
LOOPBACK = {"127.0.0.1", "localhost", "::1", "[::1]"}

if not Path(CHROMIUM).exists():
    pytest.skip(f"no {CHROMIUM}: apt-get install -y chromium", allow_module_level=True)
sync_api = pytest.importorskip(
    "playwright.sync_api", reason="no playwright: pip install playwright"
)


def wait_for(cond: Callable[[], bool], timeout_s: float = 20.0, what: str = "") -> None:
    t0 = time.monotonic()
    while not cond():
        if time.monotonic() - t0 > timeout_s:
            raise AssertionError(f"timed out after {timeout_s} s waiting for {what}")
        time.sleep(0.05)


@pytest.fixture(scope="module")
def artifacts(tmp_path_factory: pytest.TempPathFactory) -> Path:
    env = os.environ.get("MULTIPIH_ARTIFACTS")
    out = Path(env) if env else tmp_path_factory.mktemp("viewer_artifacts")
    out.mkdir(parents=True, exist_ok=True)
    return out


@pytest.fixture(scope="module")
def viewer(viewer_episodes: Path) -> Iterator[Any]:  # noqa: F811
    from multipih.viewer.app import EpisodeViewer

    v = EpisodeViewer(viewer_episodes, port=0)
    yield v
    v.close()


class Browser:
    def __init__(self, page: Any) -> None:
        self.page = page
        self.requests: list[str] = []
        self.blocked: list[str] = []
        self.console_errors: list[str] = []


@pytest.fixture(scope="module")
def browser(viewer: Any) -> Iterator[Browser]:
    profile = tempfile.mkdtemp(prefix="multipih-chromium-")
    with sync_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            profile,
            executable_path=CHROMIUM,
            headless=True,
            args=CHROMIUM_FLAGS,
            viewport={"width": 1000, "height": 680},
        )
        page = ctx.pages[0] if ctx.pages else ctx.new_page()
        b = Browser(page)

        def route(r: Any) -> None:
            url = r.request.url
            b.requests.append(url)
            host = urlparse(url).hostname or ""
            if url.startswith(("data:", "blob:")) or host in LOOPBACK:
                r.continue_()
            else:
                b.blocked.append(url)
                r.abort()

        ctx.route("**/*", route)
        page.on("console", lambda m: b.console_errors.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: b.console_errors.append(f"page error: {e}"))
        page.goto(viewer.url)
        yield b
        ctx.close()
    shutil.rmtree(profile, ignore_errors=True)


def _client(viewer: Any) -> Any:
    wait_for(lambda: len(viewer.server.get_clients()) > 0, what="the browser to connect")
    return next(iter(viewer.server.get_clients().values()))


def _peg_pixels(img: np.ndarray) -> int:
    """Pixels of the pegs' orange / yellow (saturated, red > green > blue)."""
    rgb = img[..., :3].astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return int(np.sum((r > 150) & (r - b > 90) & (g > 60) & (g < r) & (g > b + 20)))


def _peg_z(viewer: Any) -> float:
    return float(viewer.nodes.bodies[viewer.nodes.model.body_names.index("peg_plate")].position[2])


def test_page_connects(viewer: Any, browser: Browser) -> None:
    _client(viewer)
    browser.page.get_by_text("multipih view").first.wait_for(timeout=90_000)
    browser.page.get_by_role("button", name="Play").wait_for(timeout=90_000)


def test_scene_renders_with_the_peg_colours(viewer: Any, browser: Browser, artifacts: Path) -> None:
    import PIL.Image

    client = _client(viewer)
    time.sleep(1.0)  # let the meshes arrive
    t0 = time.monotonic()
    img = client.get_render(400, 600, transport_format="png", timeout=60)
    print(f"render took {time.monotonic() - t0:.2f} s")
    PIL.Image.fromarray(img).save(artifacts / "viewer_render.png")
    browser.page.screenshot(path=str(artifacts / "viewer_screenshot.png"))
    print(f"viewer artefacts in {artifacts}")
    rgb = img[..., :3].astype(float)
    assert rgb.std() > 10, "the render is blank"
    assert _peg_pixels(img) > 100, "no peg colours in the render"


def test_slider_and_play_from_the_browser_move_the_scene(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    viewer.set_playing(False)
    viewer.slider.value = 0
    z0, events0 = _peg_z(viewer), viewer.client_events
    last = viewer.episode.n_steps - 1
    slider_input = page.locator("input[inputmode='numeric'], input[inputmode='decimal']").first
    t0 = time.monotonic()
    slider_input.fill(str(last))
    slider_input.press("Enter")
    wait_for(lambda: viewer.frame == last, what="the slider's value to reach the server")
    assert viewer.client_events > events0, "the change did not come from the browser"
    assert _peg_z(viewer) < z0 - 5e-3
    print(f"slider move seen by the server after {time.monotonic() - t0:.2f} s")
    slider_input.fill("0")
    slider_input.press("Enter")
    wait_for(lambda: viewer.frame == 0, what="the slider back at 0")
    page.get_by_role("button", name="Play").click()
    wait_for(lambda: viewer.playing, what="play to start")
    wait_for(lambda: viewer.frame > 20, what="the playback to advance")
    page.get_by_role("button", name="Pause").click()
    wait_for(lambda: not viewer.playing, what="pause")
    assert _peg_z(viewer) < z0


STATE = "JSON.stringify(window.multipihStory ? window.multipihStory.state : null)"


@pytest.fixture(autouse=True)
def _patient(browser: Browser) -> None:
    """Software WebGL on a shared 2-core machine can stall the page for tens of seconds."""
    browser.page.set_default_timeout(90_000)


def _story(page: Any) -> dict[str, Any]:
    import json

    return json.loads(page.evaluate(STATE) or "null") or {}


def _wait_story(page: Any, cond: str, timeout_ms: int = 90_000) -> None:
    page.wait_for_function(
        f"(() => {{ const s = window.multipihStory && window.multipihStory.state; "
        f"return !!s && ({cond}); }})()",
        timeout=timeout_ms,
    )


def _cursors(page: Any) -> list[float]:
    """The left edge [px] of every plot's time cursor."""
    return page.evaluate(
        "Array.from(document.querySelectorAll('.multipih-story-root .ms-cursor'))"
        ".map(c => parseFloat(c.style.left))"
    )


def _plot_x(page: Any, plot: int, t: float) -> float:
    """Where time t is drawn on plot ``plot`` (0 is the stage strip), from the panel's boxes."""
    return page.evaluate(
        """([i, t]) => {
          const P = JSON.parse(document.querySelector('script.multipih-story-data').textContent);
          const wrap = document.querySelectorAll('.multipih-story-root .ms-plot')[i];
          const w = wrap.querySelector('canvas').clientWidth, l = i ? 42 : 6, r = 8;
          return l + (t - P.t0) / (P.t1 - P.t0) * (w - l - r);
        }""",
        [plot, t],
    )


def test_the_time_cursor_follows_the_slider(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    viewer.set_playing(False)
    _wait_story(page, "s.plots >= 5 && s.k >= 0")
    n_plots = len(page.locator(".multipih-story-root canvas").all())
    assert n_plots == 6, "the stage strip and five plots"
    slider_input = page.locator("input[inputmode='numeric'], input[inputmode='decimal']").first
    xs = []
    for k in (30, 150):
        slider_input.fill(str(k))  # the number box sends each change
        wait_for(lambda k=k: viewer.frame == k, timeout_s=60.0, what=f"frame {k} on the server")
        _wait_story(page, f"s.k == {k}")
        cur = _cursors(page)
        assert len(cur) == n_plots
        t = float(viewer.episode["t_s"][k])
        for i, x in enumerate(cur):
            assert x == pytest.approx(_plot_x(page, i, t), abs=1.5), (i, x)
        xs.append(cur[1])
    assert xs[1] > xs[0] + 20, "the cursor did not move right with the slider"


def test_a_click_on_a_plot_seeks(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    viewer.set_playing(False)
    viewer.slider.value = 0
    _wait_story(page, "s.k == 0")
    events0, seeks0 = viewer.client_events, _story(page)["seeks"]
    canvas = page.locator(".multipih-story-root canvas").nth(1)  # the force plot
    canvas.scroll_into_view_if_needed()
    box = canvas.bounding_box()
    assert box is not None
    ep = viewer.episode
    t0, t1 = float(ep["t_s"][0]), float(ep["t_s"][-1])
    x = 42 + 0.75 * (box["width"] - 42 - 8)
    canvas.click(position={"x": x, "y": box["height"] / 2})
    want_t = t0 + 0.75 * (t1 - t0)
    wait_for(lambda: viewer.frame > 0, timeout_s=60.0, what="the click to move the frame")
    assert viewer.client_events > events0 and _story(page)["seeks"] == seeks0 + 1
    got_t = float(ep["t_s"][viewer.frame])
    assert got_t == pytest.approx(want_t, abs=0.02 * (t1 - t0))
    _wait_story(page, f"s.k == {viewer.frame}")


def test_the_stage_bands_are_on_the_strip_the_plots_and_the_slider(
    viewer: Any, browser: Browser
) -> None:
    page = browser.page
    _client(viewer)
    _wait_story(page, "s.plots >= 5")
    stages = viewer.story.spans
    assert [sp.name for sp in stages] == ["contact_adjustment", "estimation", "insertion"]
    # the strip's pixel a quarter into each stage, near the band's top (clear of its centred
    # label), has that stage's colour
    for sp in stages:
        t = sp.t0_s + 0.25 * (sp.t1_s - sp.t0_s)
        x = _plot_x(page, 0, t)
        rgb = page.evaluate(
            """([x]) => {
              const cv = document.querySelector('.multipih-story-root canvas');
              const d = window.devicePixelRatio || 1;
              return Array.from(cv.getContext('2d').getImageData(Math.round(x * d),
                Math.round(15 * d), 1, 1).data);
            }""",
            [x],
        )
        want = np.array([int(sp.color[i : i + 2], 16) for i in (1, 3, 5)])
        # the canvas has no background: the band's own colour, at alpha 0.55
        assert np.abs(np.array(rgb[:3]) - want).max() < 25, (sp.name, rgb, want)
        assert abs(rgb[3] - 0.55 * 255) < 25, (sp.name, rgb)
    # and behind the frame slider's track
    page.wait_for_function(
        "Array.from(document.querySelectorAll('.mantine-Slider-track'))"
        ".some(t => (t.style.backgroundImage || '').includes('linear-gradient'))",
        timeout=90_000,
    )
    titles = page.evaluate(
        "JSON.parse(document.querySelector('script.multipih-story-data').textContent)"
        ".events.map(e => e.name)"
    )
    assert any(t.startswith("θ estimate") for t in titles), titles
    page.get_by_text("▼ ", exact=False).first.wait_for(timeout=90_000)  # the named event list


def test_next_event_says_where_it_landed(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    viewer.set_playing(False)
    viewer.slider.value = 70
    events0 = viewer.client_events
    page.get_by_role("button", name="Next event ▶").click()
    wait_for(lambda: viewer.frame == 100, timeout_s=60.0, what="the jump to the θ estimate")
    assert viewer.client_events > events0
    page.locator(".multipih-readout", has_text="at: θ estimate").wait_for(timeout=90_000)


def test_a_camera_preset_moves_the_browsers_camera(viewer: Any, browser: Browser) -> None:
    page = browser.page
    client = _client(viewer)
    before = np.array(client.camera.position)
    from multipih.viewer.draw import camera_preset

    want, _ = camera_preset(viewer.nodes.model, "side", viewer.episode["q"][max(viewer.frame, 0)])
    assert np.linalg.norm(want - before) > 0.02, "pick a preset away from the current view"
    events0 = viewer.client_events
    page.get_by_role("button", name="side", exact=True).click()
    wait_for(lambda: viewer.camera_name == "side", timeout_s=60.0, what="the preset")
    assert viewer.client_events > events0
    wait_for(
        lambda: np.linalg.norm(np.array(client.camera.position) - want) < 5e-3,
        timeout_s=45.0,
        what="the browser's camera to report the side view",
    )
    page.get_by_role("button", name="front", exact=True).click()
    wait_for(lambda: viewer.camera_name == "front", what="back to the front view")


def test_the_see_through_hole_plate_toggle(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    hole = [
        viewer.nodes.meshes[i]
        for i, bm in enumerate(viewer.nodes.model.meshes)
        if bm.body == "hole_plate"
    ]
    assert hole and all(h.opacity is None for h in hole)
    events0 = viewer.client_events
    page.get_by_role("tab", name="Display").click()
    box = page.get_by_label("See-through hole plate")
    box.check()
    wait_for(lambda: all(h.opacity == 0.25 for h in hole), timeout_s=60.0, what="see-through")
    assert viewer.client_events > events0
    box.uncheck()
    wait_for(lambda: all(h.opacity is None for h in hole), what="the hole plate opaque again")
    page.get_by_role("tab", name="Plots").click()


def test_the_plate_at_the_estimate_appears_after_it(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    viewer.set_playing(False)
    viewer.slider.value = 50  # before the θ estimate (frame 100)
    _wait_story(page, "s.k == 50")
    assert viewer.nodes.ghost is None or not viewer.nodes.ghost.visible
    page.locator(".multipih-readout", has_text="no estimate yet").wait_for(timeout=90_000)
    viewer.slider.value = 130  # in stage 3, after it
    _wait_story(page, "s.k == 130")
    ghost = viewer.nodes.ghost
    assert ghost is not None and ghost.visible
    page.locator(".multipih-readout", has_text="θ̂").wait_for(timeout=90_000)
    # tilted by θ̂ − θ = 0.001 rad about y relative to the true plate (test episode)
    from multipih.viewer.scene import SceneModel

    model: SceneModel = viewer.nodes.model
    T_est = model.T_tool_plate(0.001 + viewer.story.theta_truth_rad)
    T_true = model.T_tool_plate(viewer.story.theta_truth_rad)
    assert T_est is not None and T_true is not None
    np.testing.assert_allclose(ghost.position, T_est[:3, 3], atol=1e-9)
    R = T_true[:3, :3].T @ T_est[:3, :3]
    assert np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1, 1))) == pytest.approx(
        np.degrees(0.001), abs=1e-6
    )


def test_the_export_shows_the_story_offline(
    viewer: Any, browser: Browser, tmp_path: Path, artifacts: Path
) -> None:
    from multipih.experiment.episode import Episode
    from multipih.viewer.export import export_html

    out = export_html(Episode.load(viewer.entries[0].path), tmp_path / "replay.html", fps=10)
    page = browser.page.context.new_page()
    page.set_default_timeout(120_000)
    blocked: list[str] = []

    def route(r: Any) -> None:
        if r.request.url.startswith(("file:", "data:", "blob:")):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    try:
        page.goto(out.resolve().as_uri())
        _wait_story(page, "s.mode == 'export' && s.plots >= 5 && s.k >= 0", 60_000)
        panel = page.locator("#multipih-story-panel")
        assert panel.locator("canvas").count() == 6
        panel.locator(".multipih-readout", has_text="t = ").wait_for(timeout=90_000)
        assert "success" in panel.inner_text() or "aborted" in panel.inner_text()
        page.wait_for_function(
            "Array.from(document.querySelectorAll('.mantine-Slider-track'))"
            ".some(t => (t.style.backgroundImage || '').includes('linear-gradient'))",
            timeout=90_000,
        )
        # a click on the last plot seeks the play bar
        cv = panel.locator("canvas").nth(5)
        cv.scroll_into_view_if_needed()
        bb = cv.bounding_box()
        assert bb is not None
        cv.click(position={"x": 42 + 0.8 * (bb["width"] - 50), "y": bb["height"] / 2})
        _wait_story(page, "s.seeks >= 1 && s.k > 100", 60_000)
        assert not blocked, blocked
    finally:
        page.close()


def test_the_picker_switches_episodes(viewer: Any, browser: Browser) -> None:
    page = browser.page
    _client(viewer)
    assert viewer.index == 0
    events0 = viewer.client_events
    page.locator(f"[id='{viewer.picker._impl.uuid}']").click()  # the Select's input
    page.get_by_role("option", name=viewer.entries[1].label.strip()).click()
    wait_for(lambda: viewer.index == 1, what="the second episode")
    assert viewer.client_events > events0
    assert "aborted" in viewer.summary.content
    picker = page.locator(f"[id='{viewer.picker._impl.uuid}']")
    wait_for(lambda: "aborted" in picker.input_value(), what="the picker to show the new label")


@pytest.fixture
def monitor_viewer(monitor_episodes: Path) -> Iterator[Any]:  # noqa: F811
    """A second viewer, on the episode with a monitor track (closed after its test: every open
    page costs software WebGL time)."""
    from multipih.viewer.app import EpisodeViewer

    v = EpisodeViewer(monitor_episodes, port=0)
    yield v
    v.close()


def _watch(page: Any, b: Browser) -> None:
    page.on("console", lambda m: b.console_errors.append(m.text) if m.type == "error" else None)
    page.on("pageerror", lambda e: b.console_errors.append(f"page error: {e}"))


@pytest.fixture
def monitor_page(monitor_viewer: Any, browser: Browser) -> Iterator[Any]:
    """A second tab (the same browser, its requests watched) on the episode with a monitor."""
    page = browser.page.context.new_page()
    page.set_default_timeout(90_000)
    _watch(page, browser)
    page.goto(monitor_viewer.url)
    yield page
    page.close()


def _rgb(color: str) -> np.ndarray:
    return np.array([int(color[i : i + 2], 16) for i in (1, 3, 5)])


def _track_pixels(page: Any, root: str, xs: list[float], y: float) -> list[list[int]]:
    """The RGBA of the monitor track's canvas (under ``root``) at CSS pixels (x, y)."""
    return page.evaluate(
        """([root, xs, y]) => {
          const cv = document.querySelector(root + ' .ms-monitor canvas');
          const d = window.devicePixelRatio || 1, g = cv.getContext('2d');
          return xs.map(x => Array.from(g.getImageData(Math.round(x * d), Math.round(y * d),
            1, 1).data));
        }""",
        [root, xs, y],
    )


#: the track's state lane: 16 px below the canvas's top (under the title), 16 px high
STATE_LANE_Y = 24.0


def _check_track(page: Any, root: str, track: Any, x_of: Callable[[float], float]) -> None:
    """The track under ``root`` has every run of ``track`` and its legend: a run's middle has
    its state's colour, the no-reading stretch is hatched grey."""
    mon = page.locator(f"{root} .ms-monitor")
    assert mon.count() == 1
    assert mon.get_attribute("data-segments") == str(len(track.segments))
    legend = mon.locator(".ms-monitor-legend [data-state]")
    want = [*track.names, "no reading"] if track.has_no_reading else track.names
    assert legend.evaluate_all("els => els.map(e => e.dataset.state)") == want
    assert all(name in mon.inner_text() for name in want)
    for sg in track.segments:
        xa, xb = x_of(sg.t0_s), x_of(sg.t1_s)
        assert xb - xa > 8, "a run too narrow to test"
        if sg.state >= 0:
            (rgba,) = _track_pixels(page, root, [(xa + xb) / 2], STATE_LANE_Y)
            color = track.colors[sg.state]
            assert np.abs(np.array(rgba[:3]) - _rgb(color)).max() < 12, (sg, rgba, color)
            assert rgba[3] == 255, (sg, rgba)
            continue
        px = np.array(_track_pixels(page, root, list(np.arange(xa + 2, xb - 2)), STATE_LANE_Y))
        assert (px[:, :3].max(axis=1) - px[:, :3].min(axis=1) < 12).all(), px  # grey
        assert px[:, 0].min() < 190 and px[:, 0].max() > 215, px  # hatched: dark lines on light


def test_the_monitor_track_shows_its_states_legend_and_readout(
    monitor_viewer: Any, monitor_page: Any, browser: Browser
) -> None:
    # the episode without a monitor has no track
    _wait_story(browser.page, "s.plots >= 5")
    assert browser.page.locator(".multipih-story-root .ms-monitor").count() == 0
    assert _story(browser.page)["monitor"] == 0
    page = monitor_page
    viewer = monitor_viewer
    wait_for(lambda: len(viewer.server.get_clients()) > 0, what="the second tab to connect")
    _wait_story(page, "s.monitor > 0 && s.k >= 0")
    track = viewer.story.monitor
    assert track is not None and _story(page)["monitor"] == len(track.segments) == 5
    assert page.locator(".multipih-story-root canvas").count() == 7, "strip, track, five plots"
    _check_track(page, ".multipih-story-root", track, lambda t: _plot_x(page, 1, t))
    page.locator(".multipih-readout", has_text="monitor: no reading yet").wait_for()
    # at a frame in the tilted run: the readout names it, the track's cursor is there
    starts = monitor_run_frames(viewer.episode.n_steps)
    k = (starts[1] + starts[2]) // 2
    viewer.slider.value = k
    _wait_story(page, f"s.k == {k}")
    page.locator(".multipih-readout", has_text="monitor: tilted (0.93)").wait_for()
    cur = _cursors(page)
    assert len(cur) == 7
    assert cur[1] == pytest.approx(_plot_x(page, 1, float(viewer.episode["t_s"][k])), abs=1.5)


def test_the_export_keeps_the_monitor_track(
    monitor_episodes: Path,  # noqa: F811
    browser: Browser,
    tmp_path: Path,
) -> None:
    from multipih.experiment.episode import Episode
    from multipih.viewer.export import export_html
    from multipih.viewer.monitor_track import MonitorTrack

    ep = Episode.load(monitor_episodes / "c_monitor.npz")
    track = MonitorTrack.of(ep)
    assert track is not None
    out = export_html(ep, tmp_path / "monitor.html", fps=5)
    page = browser.page.context.new_page()
    page.set_default_timeout(120_000)
    _watch(page, browser)
    blocked: list[str] = []

    def route(r: Any) -> None:
        if r.request.url.startswith(("file:", "data:", "blob:")):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort()

    page.route("**/*", route)
    try:
        page.goto(out.resolve().as_uri())
        _wait_story(page, "s.mode == 'export' && s.monitor > 0 && s.k >= 0", 120_000)
        panel = page.locator("#multipih-story-panel")
        assert panel.locator("canvas").count() == 7
        cv = panel.locator(".ms-monitor canvas")
        cv.scroll_into_view_if_needed()
        w = float(cv.evaluate("c => c.clientWidth"))
        t0, t1 = float(ep["t_s"][0]), float(ep["t_s"][-1])

        def x_of(t: float) -> float:
            return 42 + (t - t0) / (t1 - t0) * (w - 42 - 8)

        _check_track(page, "#multipih-story-panel", track, x_of)
        panel.locator(".multipih-readout", has_text="monitor: no reading yet").wait_for()
        # a click in the tilted run seeks the play bar there; the readout follows
        tilted = next(
            sg for sg in track.segments if sg.state >= 0 and track.names[sg.state] == "tilted"
        )
        cv.click(position={"x": x_of(0.5 * (tilted.t0_s + tilted.t1_s)), "y": STATE_LANE_Y})
        _wait_story(page, "s.seeks >= 1", 60_000)
        panel.locator(".multipih-readout", has_text="monitor: tilted (0.93)").wait_for()
        assert not blocked, blocked
    finally:
        page.close()


def test_no_request_leaves_loopback(browser: Browser) -> None:
    assert browser.requests, "no request seen at all"
    assert not browser.blocked, browser.blocked


def test_no_console_errors(browser: Browser) -> None:
    browser.page.wait_for_timeout(500)
    assert not browser.console_errors, browser.console_errors
