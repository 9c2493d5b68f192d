"""Screenshots of the episode viewer in stages 1, 2 and 3 (docs/img/viewer_stage{1,2,3}.png),
and of the contact-state monitor's track (docs/img/viewer_monitor_track.png).

    multipih demo --out out                       # a Q1 episode (seed 0)
    python docs/figures/make_viewer_screenshots.py out/episode_Q1_seed0.npz

    multipih experiment pipeline --sets Q1 --trials 1 --monitor --out pipe   # with the track
    python docs/figures/make_viewer_screenshots.py pipe/episodes/Q1_ur5e_000.npz --monitor-track

Headless Debian chromium (``/usr/bin/chromium``) through the playwright package. The frames come
from the episode's own stage spans and events: late in stage 1 (pegs touching), just after
stage 2's θ estimate (the plate at θ̂ in green), and the last frame (every peg in; the hole
plate see-through so the inserted pegs show).
"""

from __future__ import annotations

import argparse
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
CAMERA3 = "side"  # the arm's wrist hides the plates from the front at the end
FLAGS = [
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


def stage_frames(viewer: object) -> dict[int, tuple[int, str, bool]]:
    """Per stage: (frame, camera preset, hole plate see-through)."""
    story = viewer.story  # type: ignore[attr-defined]
    spans = {sp.name: sp for sp in story.spans}
    n = story.ep.n_steps
    s1 = spans.get("contact_adjustment") or story.spans[0]
    k1 = s1.k0 + int(0.8 * (s1.k1 - s1.k0))
    est = [int(k) for k in story.targets if story.estimate_index(int(k)) > 0]
    k2 = min(est[0] + 50, n - 1) if est else (spans["estimation"].k1 - 1)
    return {1: (k1, "front", False), 2: (k2, "front", False), 3: (n - 1, CAMERA3, True)}


def monitor_frame(viewer: object) -> int:
    """A frame for the monitor's track: 90 % into stage 1 (the pegs touching, the monitor
    constrained; the cursor right of the stage strip's label)."""
    story = viewer.story  # type: ignore[attr-defined]
    if story.monitor is None:
        raise SystemExit("--monitor-track: the episode has no monitor track (pipeline --monitor)")
    spans = {sp.name: sp for sp in story.spans}
    s1 = spans.get("stage1") or story.spans[0]
    return s1.k0 + int(0.9 * (s1.k1 - s1.k0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("episode", type=Path, help="an episode file (multipih demo --out DIR)")
    ap.add_argument("--out", type=Path, default=HERE.parent / "img", help="output folder")
    ap.add_argument("--width", type=int, default=1200)
    ap.add_argument("--height", type=int, default=760)
    ap.add_argument(
        "--monitor-track",
        action="store_true",
        help="only the screenshot of the monitor's track (an episode of pipeline --monitor)",
    )
    args = ap.parse_args()

    from playwright.sync_api import sync_playwright

    from multipih.viewer.app import EpisodeViewer

    viewer = EpisodeViewer(args.episode, port=0)
    if args.monitor_track:
        frames = {0: (monitor_frame(viewer), "front", False)}
    else:
        frames = stage_frames(viewer)
    args.out.mkdir(parents=True, exist_ok=True)
    with sync_playwright() as pw:
        ctx = pw.chromium.launch_persistent_context(
            tempfile.mkdtemp(prefix="multipih_shots_"),
            executable_path="/usr/bin/chromium",
            headless=True,
            args=FLAGS,
            viewport={"width": args.width, "height": args.height},
        )
        page = ctx.pages[0] if ctx.pages else ctx.new_page()
        page.set_default_timeout(180_000)
        page.goto(viewer.url)
        page.wait_for_function(
            "window.multipihStory && window.multipihStory.state.plots >= 5", timeout=180_000
        )
        for stage, (k, camera, see_through) in frames.items():
            viewer.set_playing(False)
            viewer.hole_xray.value = see_through
            viewer.slider.value = k
            viewer.set_camera(camera)
            page.wait_for_function(f"window.multipihStory.state.k == {k}", timeout=180_000)
            time.sleep(4.0)  # the scene's messages and software WebGL
            close = page.locator(".mantine-Notification-closeButton")
            if close.count():
                close.first.click()
                time.sleep(1.0)
            if stage == 0:
                page.locator(".multipih-story-root .ms-monitor").scroll_into_view_if_needed()
                time.sleep(1.0)
            name = "viewer_monitor_track" if stage == 0 else f"viewer_stage{stage}"
            path = args.out / f"{name}.png"
            page.screenshot(path=str(path))
            print(f"{name}: frame {k}, camera {camera}: {path}")
        ctx.close()
    viewer.close()


if __name__ == "__main__":
    main()
