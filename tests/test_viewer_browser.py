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

from tests.test_viewer import viewer_episodes  # noqa: F401  (the session fixture)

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
    browser.page.get_by_text("multipih view").first.wait_for(timeout=20_000)
    browser.page.get_by_role("button", name="Play").wait_for(timeout=20_000)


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


def test_no_request_leaves_loopback(browser: Browser) -> None:
    assert browser.requests, "no request seen at all"
    assert not browser.blocked, browser.blocked


def test_no_console_errors(browser: Browser) -> None:
    browser.page.wait_for_timeout(500)
    assert not browser.console_errors, browser.console_errors
