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
            meta = json.loads(str(z["meta"]))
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


def _fmt(v: Any) -> str:
    if isinstance(v, float):
        return f"{v:.6g}"
    if isinstance(v, (list, tuple)) and all(isinstance(x, (int, float)) for x in v) and len(v) <= 8:
        return "(" + ", ".join(_fmt(x) for x in v) + ")"
    if isinstance(v, dict):
        return json.dumps(v)
    return str(v)


def summary_markdown(meta: dict[str, Any], n_steps: int) -> str:
    """The config and outcome panel: outcome, provenance, truth, stages, events, configs."""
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
        lines.append(f"- {k}: {_fmt(v)}")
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
        rest = {k: v for k, v in ev.items() if k not in ("t_s", "kind")}
        lines.append(
            f"- {_fmt(ev.get('t_s'))} s {ev.get('kind')}: "
            + ", ".join(f"{k}={_fmt(v)}" for k, v in rest.items())
        )
    if len(events) > 30:
        lines.append(f"- … {len(events) - 30} more")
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
    "PlotData",
    "episode_label",
    "event_indices",
    "next_change",
    "plot_indices",
    "plots",
    "prev_change",
    "read_meta",
    "stage_changes",
    "summary_markdown",
    "tilt_estimates",
    "true_tilt_rad",
    "y_range",
]
