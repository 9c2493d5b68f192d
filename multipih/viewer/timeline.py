"""What the viewer shows of an episode besides the 3-D scene: labels, stage changes, plot series.

Numpy only (no viser). Episodes from the simulator alone may have one stage, no events, s_p all
NaN and branch all −1: every function here accepts that.
"""

from __future__ import annotations

import json
import zipfile
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import DataFormatError
from multipih.experiment.episode import FORMAT, READ_ERRORS, Episode
from multipih.experiment.runner import decode_record
from multipih.viewer.monitor_track import MonitorTrack, monitor_summary_lines

MAX_PLOT_POINTS = 2000


def read_meta(path: str | Path) -> dict[str, Any]:
    """An episode file's ``meta`` without loading its arrays (for the picker's labels).

    Raises:
        DataFormatError: not a readable multipih episode.
    """
    p = Path(path)
    if not zipfile.is_zipfile(p):
        raise DataFormatError(f"{p}: truncated or not an episode file (not a .npz zip archive)")
    try:
        with np.load(p, allow_pickle=False) as z:
            if "meta" not in z.files:
                raise DataFormatError(f"{p}: not a multipih episode (no 'meta' entry)")
            meta = decode_record(str(z["meta"]))
    except DataFormatError:
        raise
    except READ_ERRORS as exc:
        raise DataFormatError(
            f"{p}: damaged, truncated or not an episode file ({type(exc).__name__}: {exc})"
        ) from None
    if not isinstance(meta, dict) or meta.get("format") != FORMAT:
        raise DataFormatError(f"{p}: expected format {FORMAT!r}")
    return meta


def episode_label(path: Path, meta: dict[str, Any], root: Path | None = None) -> str:
    """``"name · success · 24.8 s"``: the picker's label, the outcome in it."""
    name = (
        str(path.relative_to(root)) if root is not None and path.is_relative_to(root) else path.name
    )
    name = name.removesuffix(".npz")
    out = meta.get("outcome", {}) or {}
    kind = out.get("kind", "?")
    t = out.get("t_s")
    ts = f" · {float(t):.1f} s" if isinstance(t, (int, float)) else ""
    return f"{name} · {kind}{ts}"


def stage_changes(stage: np.ndarray) -> np.ndarray:
    """Indices k where ``stage[k] != stage[k-1]`` (the first frame of each new stage)."""
    s = np.asarray(stage)
    if s.size < 2:
        return np.zeros(0, dtype=int)
    return np.flatnonzero(s[1:] != s[:-1]) + 1


def next_change(changes: np.ndarray, k: int, n: int, event_idx: np.ndarray | None = None) -> int:
    """The first stage change (or event) after frame ``k``; the last frame if there is none."""
    cand = changes if event_idx is None else np.union1d(changes, event_idx)
    later = cand[cand > k]
    return int(later[0]) if later.size else max(n - 1, 0)


def prev_change(changes: np.ndarray, k: int, event_idx: np.ndarray | None = None) -> int:
    """The last stage change (or event) before frame ``k``; frame 0 if there is none."""
    cand = changes if event_idx is None else np.union1d(changes, event_idx)
    earlier = cand[cand < k]
    return int(earlier[-1]) if earlier.size else 0


def plot_indices(n: int, max_points: int = MAX_PLOT_POINTS) -> np.ndarray:
    """Evenly spaced frame indices (first and last included) for plots of ``n`` frames."""
    if n <= max_points:
        return np.arange(n)
    return np.unique(np.linspace(0, n - 1, max_points).round().astype(int))


def true_tilt_rad(meta: dict[str, Any]) -> float:
    """The ground-truth grasp tilt θ from ``meta["deviation"]`` (NaN if absent)."""
    dev = meta.get("deviation") or {}
    for key in ("grasp_tilt_rad", "theta_rad"):
        v = dev.get(key)
        if isinstance(v, (int, float)):
            return float(v)
    return float("nan")


def tilt_estimates(meta: dict[str, Any]) -> list[tuple[float, float]]:
    """``(t_s, theta_rad)`` of every event that carries a θ estimate, in time order."""
    out = []
    for ev in meta.get("events") or []:
        th = ev.get("theta_rad", ev.get("theta_hat_rad"))
        if isinstance(th, (int, float)) and isinstance(ev.get("t_s"), (int, float)):
            out.append((float(ev["t_s"]), float(th)))
    return sorted(out)


def event_indices(meta: dict[str, Any], t_s: np.ndarray) -> np.ndarray:
    """Frame index of each event (for the timeline's jumps)."""
    times = [
        float(ev["t_s"])
        for ev in meta.get("events") or []
        if isinstance(ev.get("t_s"), (int, float))
    ]
    if not times or t_s.size == 0:
        return np.zeros(0, dtype=int)
    return np.unique(np.clip(np.searchsorted(t_s, times), 0, t_s.size - 1))


@dataclass(frozen=True)
class PlotData:
    """One plot: x (time [s]), named series, a title."""

    title: str
    t_s: np.ndarray
    series: dict[str, np.ndarray]
    y_label: str = ""


def y_range(plot: PlotData) -> tuple[float, float]:
    """A fixed y range over the finite values (uPlot's auto range breaks on NaN gaps)."""
    vals = np.concatenate([np.asarray(v, dtype=float).ravel() for v in plot.series.values()])
    vals = vals[np.isfinite(vals)]
    if vals.size == 0:
        return (-1.0, 1.0)
    lo, hi = float(vals.min()), float(vals.max())
    pad = 0.05 * (hi - lo) if hi > lo else max(abs(hi) * 0.05, 0.5)
    return (lo - pad, hi + pad)


COLORS = ("#d62728", "#2ca02c", "#1f77b4", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf")


def plots(ep: Episode, max_points: int = MAX_PLOT_POINTS) -> list[PlotData]:
    """The viewer's plots of an episode (decimated to ``max_points``)."""
    idx = plot_indices(ep.n_steps, max_points)
    t = np.asarray(ep["t_s"], dtype=float)[idx]
    w = np.asarray(ep["wrench_pbar"], dtype=float)[idx]
    out = [
        PlotData("Force in {p̄} [N]", t, {"f_x": w[:, 0], "f_y": w[:, 1], "f_z": w[:, 2]}, "N"),
        PlotData("Moment in {p̄} [N·m]", t, {"m_x": w[:, 3], "m_y": w[:, 4], "m_z": w[:, 5]}, "N·m"),
    ]
    depth = np.asarray(ep["gt_depth_m"], dtype=float)[idx] * 1e3
    out.append(
        PlotData(
            "Insertion depth (truth) [mm]",
            t,
            {f"peg {i}": depth[:, i] for i in range(depth.shape[1])},
            "mm",
        )
    )
    names = list(ep.meta.get("stage_names") or [])
    legend = ", ".join(f"{i} {n or '—'}" for i, n in enumerate(names))
    out.append(
        PlotData(
            f"Stage ({legend})" if legend else "Stage",
            t,
            {"stage": np.asarray(ep["stage"], dtype=float)[idx]},
        )
    )
    s_p = np.asarray(ep["s_p"], dtype=float)[idx]
    branch = np.asarray(ep["branch"], dtype=float)[idx]
    note = "" if np.isfinite(s_p).any() else " — no stage 3 in this episode"
    out.append(
        PlotData(
            f"Algorithm 1: s_p and branch (−1 none, 0 impedance, 1 GMR){note}",
            t,
            {"s_p": s_p, "branch": branch},
        )
    )
    truth = true_tilt_rad(ep.meta)
    est = np.full(t.shape, np.nan)
    marks = tilt_estimates(ep.meta)
    for t_e, th in marks:
        est[t >= t_e] = th
    note = "" if marks else " — no estimate in this episode"
    out.append(
        PlotData(
            f"Tilt θ: estimate vs truth [deg]{note}",
            t,
            {"θ estimate": np.degrees(est), "θ truth": np.full(t.shape, np.degrees(truth))},
            "deg",
        )
    )
    return out


STAGE_LABELS = {
    "stage1": ("Stage 1 · constrained state", "S1 constrained state"),
    "stage2": ("Stage 2 · tilt estimation", "S2 estimation"),
    "stage3": ("Stage 3 · insertion", "S3 insertion"),
    "done": ("done", "done"),
}
STAGE_COLORS = ("#4c78a8", "#f58518", "#54a24b", "#b279a2", "#e45756", "#72b7b2", "#9d755d")


@dataclass(frozen=True)
class StageSpan:
    """A run of frames in one stage: ``k0 <= k < k1``, from ``t0_s`` to ``t1_s`` (the next
    run's first frame, or the last frame's time)."""

    name: str
    label: str
    short: str
    k0: int
    k1: int
    t0_s: float
    t1_s: float
    color: str


def stage_label(name: str) -> tuple[str, str]:
    """A stage's (label, short label): ``stage2`` is "Stage 2 · tilt estimation"."""
    if name in STAGE_LABELS:
        return STAGE_LABELS[name]
    return (name or "—", name or "—")


def stage_spans(stage: np.ndarray, t_s: np.ndarray, names: list[str]) -> list[StageSpan]:
    """The runs of equal ``stage`` (indices into ``names``), each with its label and colour
    (one colour per stage name, so a stage entered again keeps its colour)."""
    s = np.asarray(stage)
    t = np.asarray(t_s, dtype=float)
    if s.size == 0:
        return []
    starts = np.concatenate([[0], stage_changes(s)])
    ends = np.concatenate([starts[1:], [s.size]])
    out = []
    for k0, k1 in zip(starts, ends, strict=True):
        i = int(s[k0])
        name = names[i] if 0 <= i < len(names) else str(i)
        label, short = stage_label(name)
        t1 = float(t[k1]) if k1 < s.size else float(t[-1])
        out.append(
            StageSpan(
                name,
                label,
                short,
                int(k0),
                int(k1),
                float(t[k0]),
                t1,
                STAGE_COLORS[i % len(STAGE_COLORS)] if i >= 0 else "#999999",
            )
        )
    return out


@dataclass(frozen=True)
class EventMark:
    """A named moment of the episode: an event of ``meta["events"]`` or a stage change."""

    t_s: float
    frame: int
    kind: str
    name: str


def _deg(v: Any) -> str:
    return f"{np.degrees(float(v)):.2f}°" if isinstance(v, (int, float)) else "?"


def event_name(ev: dict[str, Any]) -> str:
    """A short human name for one event: ``θ estimate: θ̂ 41.57° (± 0.07°)``, ``tare``, …"""
    kind = str(ev.get("kind", "?"))
    if kind == "stage":
        label, _ = stage_label(str(ev.get("name", "")))
        return f"{label} starts"
    if kind == "tilt_estimate":
        th = ev.get("theta_rad", ev.get("theta_hat_rad"))
        std = ev.get("theta_std_rad")
        extra = f" (± {_deg(std)})" if isinstance(std, (int, float)) else ""
        return f"θ estimate: θ̂ {_deg(th)}{extra}"
    if kind == "compensation":
        lift = ev.get("lift_m")
        turn = ev.get("turn_rad")
        parts = []
        if isinstance(lift, (int, float)):
            parts.append(f"lift {lift * 1e3:.1f} mm")
        if isinstance(turn, (int, float)):
            parts.append(f"turn {_deg(turn)}")
        return "compensation" + (f": {', '.join(parts)}" if parts else "")
    if kind == "tare":
        return "tare (sensor zeroed)"
    if kind == "constrained_state":
        return "constrained state reached"
    if kind == "hole_yaw":
        return f"hole yaw: ψ {_deg(ev.get('yaw_rad'))}"
    if kind == "inserted":
        return "insertion declared complete"
    if kind == "jam_backoff":
        lift = ev.get("lift_m")
        n = ev.get("n")
        what = f"jam: back off {lift * 1e3:.1f} mm" if isinstance(lift, (int, float)) else "jam"
        return what + (f" (#{n})" if isinstance(n, int) else "")
    if kind in ("abort", "retry"):
        return f"{kind}: {ev.get('reason', '')}".rstrip(": ")
    return kind.replace("_", " ")


def event_marks(meta: dict[str, Any], t_s: np.ndarray) -> list[EventMark]:
    """Every event with a time, named (:func:`event_name`), at its frame, in time order."""
    t = np.asarray(t_s, dtype=float)
    out = []
    for ev in meta.get("events") or []:
        te = ev.get("t_s")
        if not isinstance(te, (int, float)) or t.size == 0:
            continue
        k = int(np.clip(np.searchsorted(t, float(te)), 0, t.size - 1))
        out.append(EventMark(float(te), k, str(ev.get("kind", "?")), event_name(ev)))
    return sorted(out, key=lambda m: (m.t_s, m.frame))


def jump_targets(spans: list[StageSpan], marks: list[EventMark]) -> tuple[np.ndarray, list[str]]:
    """The frames the previous / next buttons stop at (stage changes and events) and the name
    of each (several at one frame joined with " + ")."""
    names: dict[int, list[str]] = {}
    for sp in spans[1:]:
        names.setdefault(sp.k0, []).append(
            "episode over" if sp.name == "done" else f"{sp.label} starts"
        )
    changes = np.array([sp.k0 for sp in spans], dtype=int)
    for m in marks:
        if m.kind == "stage" and changes.size and np.abs(changes - m.frame).min() <= 2:
            continue  # the stage change itself (the event is stamped a step before it)
        # an event stamped one step before a stage change belongs to it
        k = m.frame + 1 if m.frame + 1 in set(changes[1:].tolist()) else m.frame
        lst = names.setdefault(k, [])
        if m.name not in lst:
            lst.append(m.name)
    frames = np.array(sorted(names), dtype=int)
    return frames, [" + ".join(names[int(k)]) for k in frames]


def next_target(frames: np.ndarray, names: list[str], k: int, n: int) -> tuple[int, str]:
    """The first jump target after frame ``k`` and its name; the last frame ("end") if none."""
    later = np.flatnonzero(frames > k)
    if later.size:
        return int(frames[later[0]]), names[int(later[0])]
    return max(n - 1, 0), "end of the episode"


def prev_target(frames: np.ndarray, names: list[str], k: int) -> tuple[int, str]:
    """The last jump target before frame ``k`` and its name; frame 0 ("start") if none."""
    earlier = np.flatnonzero(frames < k)
    if earlier.size:
        return int(frames[earlier[-1]]), names[int(earlier[-1])]
    return 0, "start of the episode"


def bands_css(spans: list[StageSpan], x0: float, x1: float, key: str = "frame") -> str:
    """A CSS ``linear-gradient`` of the stage colours over ``[x0, x1]`` in frames (``key=
    "frame"``) or seconds (``"t"``): the slider track's stage bands."""
    span = x1 - x0
    if not spans or not span > 0:
        return ""
    parts = []
    for sp in spans:
        a, b = (sp.k0, sp.k1) if key == "frame" else (sp.t0_s, sp.t1_s)
        fa = 100.0 * min(max((a - x0) / span, 0.0), 1.0)
        fb = 100.0 * min(max((b - x0) / span, 0.0), 1.0)
        parts.append(f"{sp.color} {fa:.2f}%, {sp.color} {fb:.2f}%")
    return "linear-gradient(to right, " + ", ".join(parts) + ")"


def _json_floats(a: np.ndarray, digits: int = 5) -> list[float | None]:
    """Floats for JSON: NaN and inf as null, rounded to ``digits`` significant digits."""
    out: list[float | None] = []
    for v in np.asarray(a, dtype=float).tolist():
        out.append(float(f"{v:.{digits}g}") if np.isfinite(v) else None)
    return out


def story_payload(ep: Episode, key: str = "", max_points: int = MAX_PLOT_POINTS) -> dict[str, Any]:
    """What the story panel draws (JSON-able): the plots (without the stage index, which the
    bands show), the stage spans, the named events, the decimated frames' times, and the
    contact-state monitor's track (:class:`MonitorTrack`; None without one)."""
    idx = plot_indices(ep.n_steps, max_points)
    t_all = np.asarray(ep["t_s"], dtype=float)
    names = list(ep.meta.get("stage_names") or [])
    spans = stage_spans(ep["stage"], t_all, names)
    marks = event_marks(ep.meta, t_all)
    plot_list = []
    for pd in plots(ep, max_points):
        if pd.title.startswith("Stage"):
            continue
        plot_list.append(
            {
                "title": pd.title,
                "range": list(y_range(pd)),
                "series": [
                    {"name": name, "color": COLORS[i % len(COLORS)], "y": _json_floats(v)}
                    for i, (name, v) in enumerate(pd.series.items())
                ],
            }
        )
    n = ep.n_steps
    track = MonitorTrack.of(ep)
    return {
        "id": f"{key}:{n}:{t_all[-1] if n else 0:.6f}",
        "n": n,
        "t0": float(t_all[0]) if n else 0.0,
        "t1": float(t_all[-1]) if n > 1 else 1.0,
        "t": _json_floats(t_all[idx], 8),
        "k": [int(i) for i in idx],
        "plots": plot_list,
        "stages": [
            {
                "name": sp.name,
                "label": sp.label,
                "short": sp.short,
                "k0": sp.k0,
                "k1": sp.k1,
                "t0": sp.t0_s,
                "t1": sp.t1_s,
                "color": sp.color,
            }
            for sp in spans
        ],
        "events": [{"t": m.t_s, "k": m.frame, "kind": m.kind, "name": m.name} for m in marks],
        "slider_bands": bands_css(spans, 0, max(n - 1, 1)),
        "monitor": track.payload(idx) if track is not None else None,
    }


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, tuple)) and all(isinstance(x, (int, float)) for x in v) and len(v) <= 8:
        return "(" + ", ".join(_fmt(x) for x in v) + ")"
    if isinstance(v, dict):
        return json.dumps(v)
    return str(v)


def _in_degrees(key: str, value: Any) -> tuple[str, Any]:
    """``("grasp_tilt_rad", 0.7459)`` → ``("grasp_tilt_deg", 42.74)``: angles as the readout
    gives them (numbers and lists of numbers; anything else unchanged)."""
    if not key.endswith("_rad"):
        return key, value
    deg = key.removesuffix("_rad") + "_deg"
    if isinstance(value, (int, float)) and not isinstance(value, bool):
        return deg, round(float(np.degrees(value)), 4)
    if isinstance(value, list) and all(isinstance(x, (int, float)) for x in value):
        return deg, [round(float(np.degrees(x)), 4) for x in value]
    return key, value


def summary_markdown(meta: dict[str, Any], n_steps: int) -> str:
    """The config and outcome panel: outcome, provenance, truth, stages, events, the
    contact-state monitor (if the episode has one), configs."""
    out = meta.get("outcome") or {}
    set_name = (meta.get("set") or {}).get("name", "?")
    lines = [
        f"**Outcome: {out.get('kind', '?')}** at {_fmt(out.get('t_s', float('nan')))} s — "
        f"{out.get('message', '')}",
        "",
        f"set **{set_name}**, {meta.get('n_pegs', '?')} pegs, seed {meta.get('seed')}, "
        f"{n_steps} steps; created {meta.get('created', '?')}, "
        f"multipih {meta.get('package_version', '?')} "
        f"@ {meta.get('git_revision', '?')}",
        "",
        "**Deviation (ground truth)**",
        "",
    ]
    for k, v in (meta.get("deviation") or {}).items():
        name, value = _in_degrees(k, v)
        lines.append(f"- {name}: {_fmt(value)}")
    stages = meta.get("stages") or []
    if stages:
        lines += ["", "**Stages**", ""]
        for s in stages:
            lines.append(
                f"- {s.get('name') or '—'}: {_fmt(s.get('t_start_s'))} – {_fmt(s.get('t_end_s'))} s"
            )
    events = meta.get("events") or []
    lines += ["", f"**Events** ({len(events)})", ""]
    for ev in events[:30]:
        rest = dict(_in_degrees(k, v) for k, v in ev.items() if k not in ("t_s", "kind", "name"))
        lines.append(
            f"- {_fmt(ev.get('t_s'))} s **{event_name(ev)}**"
            + (": " + ", ".join(f"{k}={_fmt(v)}" for k, v in rest.items()) if rest else "")
        )
    if len(events) > 30:
        lines.append(f"- … {len(events) - 30} more")
    mon = meta.get("monitor")
    if isinstance(mon, dict):
        lines += ["", *monitor_summary_lines(mon)]
    lines += [
        "",
        "**Controller**",
        "",
        "```",
        json.dumps(meta.get("controller"), indent=1)[:3000],
        "```",
    ]
    lines += ["", "**Setup**", "", "```", json.dumps(meta.get("setup"), indent=1)[:4000], "```"]
    return "\n".join(lines)


__all__ = [
    "STAGE_COLORS",
    "EventMark",
    "PlotData",
    "StageSpan",
    "bands_css",
    "episode_label",
    "event_indices",
    "event_marks",
    "event_name",
    "jump_targets",
    "next_change",
    "next_target",
    "plot_indices",
    "plots",
    "prev_change",
    "prev_target",
    "read_meta",
    "stage_changes",
    "stage_label",
    "stage_spans",
    "story_payload",
    "summary_markdown",
    "tilt_estimates",
    "true_tilt_rad",
    "y_range",
]
