"""The in-loop contact-state monitor's track of an episode, as the viewer shows it.

An episode of format version 2 may carry the monitor's reading of every recorded step
(:meth:`multipih.experiment.episode.Episode.with_monitor`, written by ``multipih experiment
pipeline --monitor``): ``monitor_state`` (an index into ``meta["monitor"]["states"]``, −1 where
the monitor had no reading yet) and ``monitor_proba`` (the posterior over the states). Here it
becomes runs of one state (:class:`MonitorSegment`, one colour per state), the posterior of the
state chosen at each step, the readout's line and the story panel's data.

Numpy only (no viser).
"""

from __future__ import annotations

import html
from dataclasses import dataclass
from typing import Any

import numpy as np

from multipih.exceptions import DataFormatError
from multipih.experiment.episode import Episode

#: one colour per state of the packaged monitors (Okabe–Ito: told apart with colour blindness)
MONITOR_STATE_COLORS = {
    "free": "#56b4e9",
    "touch": "#e69f00",
    "constrained": "#cc79a7",
    "tilted": "#d55e00",
    "aligned": "#0072b2",
    "seated": "#009e73",
}
#: for state names not above, in order
OTHER_STATE_COLORS = ("#f0e442", "#999933", "#882255", "#44aa99", "#332288", "#aa4499")
NO_READING = "no reading"
NO_READING_COLOR = "#d9d9d9"
#: more runs than this and the track is drawn from the plots' decimated frames
MAX_SEGMENTS = 2000


def state_colors(names: list[str]) -> list[str]:
    """The colour of each state (its own one if known, else the next of the others)."""
    out, other = [], 0
    for name in names:
        c = MONITOR_STATE_COLORS.get(name)
        if c is None:
            c = OTHER_STATE_COLORS[other % len(OTHER_STATE_COLORS)]
            other += 1
        out.append(c)
    return out


@dataclass(frozen=True)
class MonitorSegment:
    """A run of frames ``k0 <= k < k1`` in which the monitor read one state (``state`` an index
    into the state names, −1: no reading yet), from ``t0_s`` to ``t1_s`` (the next run's first
    frame, or the last frame's time)."""

    state: int
    k0: int
    k1: int
    t0_s: float
    t1_s: float


def monitor_segments(state: np.ndarray, t_s: np.ndarray) -> list[MonitorSegment]:
    """The runs of equal ``state`` over the frames, in time order.

    Raises:
        DataFormatError: ``state`` and ``t_s`` differ in length.
    """
    s = np.asarray(state).reshape(-1)
    t = np.asarray(t_s, dtype=float).reshape(-1)
    if s.shape != t.shape:
        raise DataFormatError(
            f"monitor track: expected one state per frame ({t.size}), got {s.size}"
        )
    if s.size == 0:
        return []
    starts = np.concatenate([[0], np.flatnonzero(s[1:] != s[:-1]) + 1])
    ends = np.concatenate([starts[1:], [s.size]])
    return [
        MonitorSegment(
            int(s[k0]), int(k0), int(k1), float(t[k0]), float(t[k1] if k1 < s.size else t[-1])
        )
        for k0, k1 in zip(starts, ends, strict=True)
    ]


def _pct(v: Any) -> str:
    return f"{100 * float(v):.1f} %" if isinstance(v, (int, float)) and np.isfinite(v) else "—"


def _us(v: Any) -> str:
    return f"{float(v):.0f} µs" if isinstance(v, (int, float)) and np.isfinite(v) else "—"


def conflict_counts(text: Any) -> dict[str, list[tuple[str, int]]]:
    """``"stage2:free=438;stage3:touch=3"`` (``InLoopScore.row``) as ``{"stage2": [("free",
    438)], "stage3": [("touch", 3)]}``; anything unreadable is left out."""
    out: dict[str, list[tuple[str, int]]] = {}
    for part in str(text or "").split(";"):
        stage, _, rest = part.partition(":")
        name, _, count = rest.partition("=")
        if stage and name and count.strip().isdigit():
            out.setdefault(stage.strip(), []).append((name.strip(), int(count)))
    return out


#: the scores :class:`~multipih.experiment.monitoring.InLoopScore` stores, written out
_KNOWN = (
    "states",
    "source",
    "monitor_agreement",
    "monitor_scored_steps",
    "monitor_stage_conflict",
    "monitor_conflicts",
    "monitor_us_median",
    "monitor_us_p999",
    "monitor_us_max",
)


def monitor_summary_lines(mon: dict[str, Any]) -> list[str]:
    """The config panel's section on ``meta["monitor"]`` (markdown lines): where the monitor
    came from, its agreement with the true state, its steps outside the strategy's stage (per
    stage and state), its cost per step, and any other entry as it is."""
    lines = [
        "**Contact-state monitor** (in the loop)",
        "",
        f"- source: `{mon.get('source', '?')}`",
        f"- states: {', '.join(map(str, mon.get('states') or [])) or '—'}",
    ]
    if "monitor_agreement" in mon or "monitor_scored_steps" in mon:
        lines.append(
            f"- agreement with the true state: {_pct(mon.get('monitor_agreement'))} "
            f"of {mon.get('monitor_scored_steps', '?')} scored steps"
        )
    if "monitor_stage_conflict" in mon or "monitor_conflicts" in mon:
        per = conflict_counts(mon.get("monitor_conflicts"))
        detail = "; ".join(
            f"{stage}: " + ", ".join(f"{name} {n}" for name, n in pairs)
            for stage, pairs in per.items()
        )
        lines.append(
            f"- outside the strategy's stage: {_pct(mon.get('monitor_stage_conflict'))}"
            + (f" ({detail})" if detail else "")
        )
    if any(k in mon for k in ("monitor_us_median", "monitor_us_p999", "monitor_us_max")):
        lines.append(
            f"- cost per step: median {_us(mon.get('monitor_us_median'))}, "
            f"p99.9 {_us(mon.get('monitor_us_p999'))}, max {_us(mon.get('monitor_us_max'))}"
        )
    for k, v in mon.items():
        if k not in _KNOWN:
            lines.append(f"- {k}: {v:.6g}" if isinstance(v, float) else f"- {k}: {v}")
    return lines


class MonitorTrack:
    """The monitor's reading of every frame of one episode.

    Args:
        state_names: the states (``meta["monitor"]["states"]``).
        state: (N,) index into ``state_names`` per frame, −1: no reading yet.
        proba: (N, n_states) the posterior per frame.
        t_s: (N,) the frames' times [s].
        info: the rest of ``meta["monitor"]`` (source, scores).

    Raises:
        DataFormatError: the shapes disagree or a state index is out of range.
    """

    def __init__(
        self,
        state_names: list[str],
        state: np.ndarray,
        proba: np.ndarray,
        t_s: np.ndarray,
        info: dict[str, Any] | None = None,
    ) -> None:
        self.names = [str(n) for n in state_names]
        self.colors = state_colors(self.names)
        self.state = np.asarray(state, dtype=int).reshape(-1)
        self.proba = np.asarray(proba, dtype=float)
        self.t_s = np.asarray(t_s, dtype=float).reshape(-1)
        self.info = dict(info or {})
        n, m = self.t_s.size, len(self.names)
        if self.state.shape != (n,) or self.proba.shape != (n, m):
            raise DataFormatError(
                f"monitor track: expected state ({n},) and proba ({n}, {m}), "
                f"got {self.state.shape} and {self.proba.shape}"
            )
        if n and (self.state.min() < -1 or self.state.max() >= m):
            raise DataFormatError(
                f"monitor track: expected state indices in [-1, {m - 1}], "
                f"got [{self.state.min()}, {self.state.max()}]"
            )
        self.segments = monitor_segments(self.state, self.t_s)
        read = self.state >= 0
        #: the posterior of the state read at each frame (NaN where there is no reading)
        self.chosen_proba = np.full(n, np.nan)
        self.chosen_proba[read] = self.proba[np.flatnonzero(read), self.state[read]]
        self._allowed: dict[str, frozenset[str]] | None = None

    @classmethod
    def of(cls, ep: Episode) -> MonitorTrack | None:
        """The track of ``ep``, or None if it has none (a version-1 file, or no ``--monitor``)."""
        if not ep.has_monitor:
            return None
        mon = dict(ep.meta.get("monitor") or {})
        names = list(mon.pop("states", None) or [])
        return cls(names, ep["monitor_state"], ep["monitor_proba"], ep["t_s"], mon)

    @property
    def source(self) -> str:
        return str(self.info.get("source", ""))

    @property
    def has_no_reading(self) -> bool:
        return bool(np.any(self.state < 0))

    def name_at(self, k: int) -> str:
        """The state read at frame ``k`` (:data:`NO_READING` before the first reading)."""
        s = int(self.state[k])
        return self.names[s] if s >= 0 else NO_READING

    def color_at(self, k: int) -> str:
        s = int(self.state[k])
        return self.colors[s] if s >= 0 else NO_READING_COLOR

    def stage_states(self, stage_name: str) -> frozenset[str] | None:
        """The states the strategy's stage ``stage_name`` moves through, as the in-loop score
        counts conflicts (:data:`multipih.experiment.monitoring.STAGE_STATES`); None: any."""
        if self._allowed is None:
            from multipih.experiment.monitoring import STAGE_STATES

            self._allowed = dict(STAGE_STATES)
        return self._allowed.get(stage_name)

    def outside_stage(self, k: int, stage_name: str) -> bool:
        """Whether the state read at ``k`` is one the score counts as a conflict with the
        stage ``stage_name`` (:meth:`stage_states`)."""
        allowed = self.stage_states(stage_name)
        return int(self.state[k]) >= 0 and allowed is not None and self.name_at(k) not in allowed

    def readout_html(self, k: int, stage_name: str = "", stage_short: str = "") -> str:
        """The readout's line: ``■ monitor: tilted (0.93)``, or that there is no reading yet;
        with the stage's expected states when the score counts it as a conflict with the
        stage ``stage_name`` (shown as ``stage_short``)."""
        e = html.escape
        sw = f'<span style="color:{self.color_at(k)}">■</span>'
        if int(self.state[k]) < 0:
            return f"{sw} monitor: <i>{NO_READING} yet</i>"
        p = self.chosen_proba[k]
        line = f"{sw} monitor: <b>{e(self.name_at(k))}</b>"
        if np.isfinite(p):
            line += f" ({p:.2f})"
        if stage_name and self.outside_stage(k, stage_name):
            allowed = self.stage_states(stage_name) or frozenset()
            order = [n for n in self.names if n in allowed]
            line += (
                f" · stage conflict ({e(stage_short or stage_name)} expects {e(', '.join(order))})"
            )
        return line

    def payload(self, idx: np.ndarray) -> dict[str, Any]:
        """The story panel's data of the track (JSON-able): the states and their colours, the
        runs (from the decimated frames ``idx`` if there are more than :data:`MAX_SEGMENTS`),
        and the state and its posterior at each of ``idx``."""
        segs = self.segments
        if len(segs) > MAX_SEGMENTS:
            n = self.t_s.size
            segs = [
                MonitorSegment(
                    sg.state,
                    int(idx[sg.k0]),
                    int(idx[sg.k1]) if sg.k1 < idx.size else n,
                    sg.t0_s,
                    sg.t1_s,
                )
                for sg in monitor_segments(self.state[idx], self.t_s[idx])
            ]
        p = self.chosen_proba[idx]
        src = self.source
        return {
            "title": "Contact state (monitor" + (f", {src})" if src else ")"),
            "source": src,
            "states": [
                {"name": n, "color": c} for n, c in zip(self.names, self.colors, strict=True)
            ],
            "no_reading": {"name": NO_READING, "color": NO_READING_COLOR},
            "has_no_reading": self.has_no_reading,
            "segments": [
                {"s": sg.state, "k0": sg.k0, "k1": sg.k1, "t0": sg.t0_s, "t1": sg.t1_s}
                for sg in segs
            ],
            "s": [int(v) for v in self.state[idx]],
            "p": [round(float(v), 3) if np.isfinite(v) else None for v in p],
        }


__all__ = [
    "MAX_SEGMENTS",
    "MONITOR_STATE_COLORS",
    "NO_READING",
    "NO_READING_COLOR",
    "MonitorSegment",
    "MonitorTrack",
    "conflict_counts",
    "monitor_segments",
    "monitor_summary_lines",
    "state_colors",
]
