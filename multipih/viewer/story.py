"""An episode told as an insertion: stages, named events, the estimate, the readout per frame.

Numpy only (no viser): the episode viewer and the HTML export both draw from one
:class:`EpisodeStory`, so the exported page says what the live viewer says.
"""

from __future__ import annotations

import html
from typing import Any

import numpy as np

from multipih.experiment.episode import Episode
from multipih.viewer import timeline as tl
from multipih.viewer.draw import PEG_STATE_RGB, seated_depth_m
from multipih.viewer.monitor_track import MonitorTrack
from multipih.viewer.scene import PEG_STATE_NAMES

BRANCHES = {
    -1: "none",
    0: "impedance",
    1: "GMR",
    2: "GMR sample",
    3: "teacher",
    4: "hold (free space)",
}


def _hex(rgb: tuple[int, int, int]) -> str:
    return "#{:02x}{:02x}{:02x}".format(*rgb)


#: the readout's colour per peg state (free: the pegs' own orange)
PEG_STATE_HEX = tuple(
    _hex(PEG_STATE_RGB.get(i) or (242, 140, 26)) for i in range(len(PEG_STATE_NAMES))
)


class EpisodeStory:
    """What the viewer tells about one episode besides the 3-D scene.

    Args:
        ep: the episode.
        key: a name for the episode (its path): part of the story panel's payload id.
    """

    def __init__(self, ep: Episode, key: str = "") -> None:
        self.ep = ep
        meta = ep.meta
        t = np.asarray(ep["t_s"], dtype=float)
        self.t_s = t
        self.stage_names = list(meta.get("stage_names") or [])
        self.substate_names = list(meta.get("substate_names") or [])
        self.spans = tl.stage_spans(ep["stage"], t, self.stage_names)
        self.marks = tl.event_marks(meta, t)
        self.targets, self.target_names = tl.jump_targets(self.spans, self.marks)
        self.theta_truth_rad = tl.true_tilt_rad(meta)
        self.estimates = tl.tilt_estimates(meta)  # (t_s, θ̂) in time order
        self._est_t = np.array([te for te, _ in self.estimates], dtype=float)
        self.seated_m = seated_depth_m(meta)
        #: the in-loop contact-state monitor's track (None: the episode has none)
        self.monitor = MonitorTrack.of(ep)
        self.key = key
        self._payload: dict[str, Any] | None = None

    @property
    def payload(self) -> dict[str, Any]:
        """The story panel's data (:func:`timeline.story_payload`), built once."""
        if self._payload is None:
            self._payload = tl.story_payload(self.ep, self.key)
        return self._payload

    def estimate_index(self, k: int) -> int:
        """How many θ estimates were made by frame ``k`` (0: none yet)."""
        if not self._est_t.size:
            return 0
        return int(np.searchsorted(self._est_t, self.t_s[k], side="right"))

    def theta_hat_rad(self, k: int) -> float | None:
        """The latest θ estimate at frame ``k``, or None before the first."""
        i = self.estimate_index(k)
        return self.estimates[i - 1][1] if i else None

    def event_at(self, k: int) -> str:
        """The name of the jump target at frame ``k`` ("" if none is there)."""
        i = np.flatnonzero(self.targets == k)
        return self.target_names[int(i[0])] if i.size else ""

    def next_event(self, k: int) -> tuple[int, str]:
        return tl.next_target(self.targets, self.target_names, k, self.ep.n_steps)

    def prev_event(self, k: int) -> tuple[int, str]:
        return tl.prev_target(self.targets, self.target_names, k)

    def stage_at(self, k: int) -> tl.StageSpan | None:
        for sp in self.spans:
            if sp.k0 <= k < sp.k1:
                return sp
        return self.spans[-1] if self.spans else None

    def readout_html(self, k: int, peg_states: np.ndarray | None = None) -> str:
        """The readout of frame ``k`` as HTML (``data-k`` / ``data-t`` for the story panel).

        Args:
            k: the frame.
            peg_states: each peg's state at ``k`` (:meth:`SceneModel.peg_states`), or None.
        """
        ep = self.ep
        t = float(self.t_s[k])
        sp = self.stage_at(k)
        ui = int(ep["substate"][k])
        sub = self.substate_names[ui] if 0 <= ui < len(self.substate_names) else str(ui)
        f = ep["wrench_pbar"][k]
        depth = ep["gt_depth_m"][k] * 1e3
        s_p = float(ep["s_p"][k])
        branch = BRANCHES.get(int(ep["branch"][k]), str(int(ep["branch"][k])))
        e = html.escape
        stage = f'<b style="color:{sp.color}">■</b> <b>{e(sp.label)}</b>' if sp is not None else "—"
        lines = [
            f"<b>t = {t:.3f} s</b> (frame {k} of {ep.n_steps - 1}) · {stage} / {e(sub or '—')}",
            f"F = ({f[0]:.2f}, {f[1]:.2f}, {f[2]:.2f}) N · "
            f"M = ({f[3]:.3f}, {f[4]:.3f}, {f[5]:.3f}) N·m",
            f"depth {depth.min():.2f} to {depth.max():.2f} mm · "
            f"contacts {int(ep['contact_count'][k])} · "
            f"s_p {'—' if not np.isfinite(s_p) else f'{s_p:.3f}'} · branch {branch}",
        ]
        th = self.theta_hat_rad(k)
        truth = np.degrees(self.theta_truth_rad)
        if th is not None:
            lines.append(
                f"θ̂ <b>{np.degrees(th):.2f}°</b> vs θ {truth:.2f}° (truth): "
                f"error {np.degrees(th) - truth:+.2f}° · "
                '<span style="color:#3cc85a">■</span> plate where it is believed'
            )
        else:
            lines.append(f"θ {truth:.2f}° (truth) · no estimate yet")
        if peg_states is not None and peg_states.size:
            marks = "".join(
                f'<span title="peg {i}: {PEG_STATE_NAMES[int(s)]}" '
                f'style="color:{PEG_STATE_HEX[int(s)]}">●</span>'
                for i, s in enumerate(peg_states)
            )
            counts = ", ".join(
                f"{int(np.sum(peg_states == s))} {name}"
                for s, name in enumerate(PEG_STATE_NAMES)
                if np.any(peg_states == s)
            )
            lines.append(f"pegs {marks} {counts}")
        if self.monitor is not None:
            lines.append(
                self.monitor.readout_html(k, sp.name if sp else "", sp.short if sp else "")
            )
        here = self.event_at(k)
        if here:
            lines.append(f"▼ <b>at: {e(here)}</b>")
        nk, name = self.next_event(k)
        if nk > k:
            lines.append(f"next event: {e(name)} at {self.t_s[nk]:.2f} s")
        return (
            f'<div class="multipih-readout" data-k="{k}" data-t="{t:.6f}" '
            'style="font-size:0.8em;line-height:1.4">' + "<br>".join(lines) + "</div>"
        )


def peg_state_legend_html() -> str:
    """The colours of the peg states, for the Display panel."""
    return (
        '<div style="font-size:0.8em">pegs: '
        + " ".join(
            f'<span style="color:{c}">●</span> {name}'
            for c, name in zip(PEG_STATE_HEX, PEG_STATE_NAMES, strict=True)
        )
        + ' · <span style="color:#3cc85a">■</span> plate at θ̂ (after the estimate)</div>'
    )


__all__ = ["PEG_STATE_HEX", "EpisodeStory", "peg_state_legend_html"]
