"""multipih teach in a real browser: a person's demonstration, scripted (Debian's chromium,
headless, driven by playwright; skipped without them, as tests/test_viewer_browser.py).

The page's own controls drive it: Start, a drag of the gizmo's ring with pointer events, a Turn
button, the ← key, Stop and Save; the file it writes loads with ``load_demos``.
"""

from __future__ import annotations

import io
import math
import shutil
import tempfile
import time
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from tests.test_viewer_browser import CHROMIUM, CHROMIUM_FLAGS, wait_for

sync_api = pytest.importorskip("playwright.sync_api", reason="no playwright")

W, H = 1000, 700


@pytest.fixture(scope="module")
def app(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Any]:
    from multipih.viewer.teach import TeachApp, TeachConfig, TeachSession
    from tests.conftest import small_set

    out = tmp_path_factory.mktemp("teach") / "tiny3_teach.npz"
    cfg = TeachConfig(drive="wrist", realtime=0.5, time_limit_s=600.0)  # slow: a loaded machine
    a = TeachApp(TeachSession(small_set(), cfg), out, port=0)
    yield a
    a.close()


@pytest.fixture(scope="module")
def page(app: Any) -> Iterator[Any]:
    profile = tempfile.mkdtemp(prefix="multipih-chromium-")
    with sync_api.sync_playwright() as p:
        ctx = p.chromium.launch_persistent_context(
            profile,
            executable_path=CHROMIUM,
            headless=True,
            args=CHROMIUM_FLAGS,
            viewport={"width": W, "height": H},
        )
        pg = ctx.pages[0] if ctx.pages else ctx.new_page()
        pg.set_default_timeout(180_000)
        pg.goto(app.url)
        yield pg
        ctx.close()
    shutil.rmtree(profile, ignore_errors=True)


def _shot(page: Any) -> np.ndarray:
    import PIL.Image

    return np.asarray(PIL.Image.open(io.BytesIO(page.screenshot())).convert("RGB")).astype(int)


def test_a_person_demonstrates_and_saves(app: Any, page: Any) -> None:
    from multipih.experiment.demonstrations import load_demos

    s = app.session
    t_start = time.monotonic()
    page.get_by_role("button", name="Start").click()
    wait_for(lambda: s.running, timeout_s=120.0, what="Start to reach the server")
    assert app.client_events >= 1
    page.locator(".multipih-teach-readout", has_text="running").wait_for(timeout=180_000)

    # the gizmo: its pixels are what changes when only it is hidden (the cell held still)
    wait_for(lambda: len(app.server.get_clients()) > 0, timeout_s=60.0, what="the client")
    time.sleep(2.0)
    with s.lock:
        app.handle.visible = False
        time.sleep(3.0)
        without = _shot(page)
        app.handle.visible = True
        time.sleep(3.0)
        with_ = _shot(page)
    ring = np.abs(with_ - without).sum(axis=2) > 60
    ring[:, int(0.66 * W) :] = False  # not the panel
    ys, xs = np.nonzero(ring)
    assert xs.size > 30, "the gizmo's ring is not drawn"
    # a drag along the ring from one of its pixels; a pixel of the drawn line can sit just off
    # the ring's pick area, so a few pixels along it are tried (each drag is a few degrees)
    order = np.argsort(ys)
    dragged = False
    for frac in (0.5, 0.35, 0.65, 0.2, 0.8):
        k = int(order[int(frac * (ys.size - 1))])
        x0, y0 = float(xs[k]), float(ys[k])
        events0 = app.client_events
        page.mouse.move(x0, y0)
        page.mouse.down()
        for dx in (1, 2, 3):  # a few pixels are degrees
            page.mouse.move(x0 + dx, y0 + 0.3 * dx)
            time.sleep(0.05)
        page.mouse.up()
        t0 = time.monotonic()
        while time.monotonic() - t0 < 30.0 and app.client_events <= events0:
            time.sleep(0.2)
        if app.client_events > events0:
            dragged = True
            break
        print(f"no event from a drag at ({x0:.0f}, {y0:.0f}); the next pixel of the ring")
    assert dragged, "no drag on the ring reached the server"
    wait_for(lambda: abs(s.target_rad) > 1e-4, timeout_s=30.0, what="the drag to set a target")
    assert abs(math.degrees(s.target_rad)) <= s.config.max_target_deg + 1e-9
    print(f"drag: target {math.degrees(s.target_rad):+.2f}°")

    # a Turn button, then the ← key
    def one_degree_below() -> bool:  # the target 1° below where the plate had turned
        return -math.radians(1.0) - 1e-9 <= s.target_rad - s.turned_rad <= 1e-9

    page.get_by_role("button", name="◀ Turn −1°").click()
    wait_for(lambda: app.n_nudges == 1, timeout_s=90.0, what="the Turn button")
    assert one_degree_below()
    page.evaluate("document.activeElement && document.activeElement.blur()")
    page.keyboard.press("ArrowLeft")
    wait_for(lambda: app.n_nudges == 2, timeout_s=90.0, what="the ← key")
    assert one_degree_below()
    print(f"after the key: {s.status()}")
    wait_for(lambda: s.status()["t_s"] > 2.0, timeout_s=180.0, what="2 s of the demonstration")

    page.get_by_role("button", name="Stop").click()
    wait_for(lambda: not s.running, timeout_s=120.0, what="Stop")
    page.get_by_role("button", name="Save").click()
    wait_for(lambda: app.saved is not None, timeout_s=120.0, what="Save")
    page.get_by_text("Saved 1 demonstration").wait_for(timeout=180_000)
    d = load_demos(app.saved)
    assert d.n_demos == 1 and list(d.driver) == ["teacher"]
    assert d.outcome[0] in ("stopped", "success"), d.outcome  # not a force limit or timeout
    assert d.set_name == "tiny3" and d.xi.shape[0] > 40  # 100 Hz rows of more than 0.4 s
    assert np.any(np.abs(d.xi[:, 3]) > 1e-4), "the person's ω_y is not in ξ"
    assert np.all(d.omega_exec[np.abs(d.xi[:, 3]) > 0] != 0)
    print(
        f"demonstration of {d.t_s[-1]:.2f} s saved; "
        f"test wall time {time.monotonic() - t_start:.0f} s"
    )


def test_a_drawn_frame_shows_the_wrench(app: Any) -> None:
    assert app.n_drawn > 5
    assert app.nodes is not None and app.nodes._wrench_visible


def test_saving_a_path_it_cannot_write_says_so(app: Any, tmp_path: Path) -> None:
    folder = tmp_path / "a_folder.npz"
    folder.mkdir()
    old = app.out
    app.out = folder
    try:
        assert app.save() is None  # a notification, not an exception
    finally:
        app.out = old
