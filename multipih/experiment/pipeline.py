"""Full three-stage episodes from random grasp tilts: the whole strategy's success and cycle time.

``multipih experiment pipeline --sets Q1 Q2 Q3 --trials N --out DIR`` runs N episodes per set
drawn the honest way (:mod:`multipih.scenario`: the truth around the cell's belief), in parallel
and resumable. An episode ends when the strategy declares the insertion complete from its own
measurements (:mod:`multipih.control.completion`); the simulator's truth only scores that claim
(a claim with a peg short of full depth is a ``false_completion`` failure) and records when every
peg first reached full depth, reported beside the declared cycle time. It writes
``summary.json`` (keyed by set), ``pipeline.md`` / ``pipeline.csv`` (success rate, per-stage
and total cycle time, estimation error, failure reasons by stage) and one episode file per
trial under ``episodes/``. At the end it prints ``pipeline.md``, the files written and, last,
``summary.json`` as one JSON line.
"""

from __future__ import annotations

import argparse
import csv
import math
import time
from collections.abc import Callable
from dataclasses import asdict
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import ConfigError
from multipih.experiment.episode import Episode, EpisodeRecorder, git_revision
from multipih.experiment.options import (
    add_sets_argument,
    check_sets,
    existing,
    json_text,
    print_report,
)
from multipih.experiment.runner import (
    add_force_new_argument,
    add_scheduler_argument,
    check_scheduler,
    run_trials,
)
from multipih.experiment.skills import (
    Skill,
    load_bundle,
    load_skill,
    skill_available,
    skill_digest,
)
from multipih.experiment.stage1 import (
    Stage1Criteria,
    add_spread_arguments,
    check_truth,
    spread_from_args,
)
from multipih.geometry import PegHoleSet, load_set
from multipih.model import SceneConfig
from multipih.monitoring.jam import JamConfig
from multipih.scenario import CellBelief, TruthSpread, cell_friction, draw_scenario
from multipih.sim import InitialDeviation, Observation, PoseIncrement, SensorConfig, Sim, SimConfig
from multipih.strategy import Stage, StrategyConfig, ThreeStageStrategy

#: the simulator of full episodes: the strategy declares the insertion complete itself (its
#: measured completion rule); the truth only scores the claim (``Sim.declare_inserted``)
PIPELINE_SIM = SimConfig(time_limit_s=240.0, stop_on_success=False)


def draw_deviation(
    peg_set: PegHoleSet, rng: np.random.Generator, spread: TruthSpread | None = None
) -> InitialDeviation:
    """The truth of one honest scene (:func:`multipih.scenario.draw_scenario`), with the start
    from the belief."""
    return draw_scenario(peg_set, rng, spread).truth


def make_strategy(
    sim: Sim,
    *,
    method: str = "E",
    seed: int = 0,
    mu: float | None = None,
    belief: CellBelief | None = None,
    search: str = "directed",
    skill: Skill | None = None,
    part: PegHoleSet | None = None,
    jam: JamConfig | None = None,
    monitor: Any = None,
) -> ThreeStageStrategy:
    """The strategy for a simulator's set, with the set's learned skill and calibrated μ*;
    stage 1 searches with the belief's prior (default :func:`cell_belief`).

    The skill is ``skill`` (a bundle from ``multipih commission``, :func:`load_bundle`) or the
    packaged one of the set's name. μ* is ``mu`` if given, else the skill's. Without either the
    strategy refuses (:func:`resolve_skill`): the spec's friction is a nominal (handbook) value
    — in the simulator it *is* the true μ, so using it as μ* would leak the truth. ``part``:
    the nominal spec the cell knows (default the simulator's; a cell with a drawn true
    friction, :func:`multipih.scenario.cell_friction`, simulates another μ). ``jam``: stage 3's
    jam detection (off by default), with ``monitor`` (an ``OnlineMonitor``) for its state.
    """
    from dataclasses import replace

    nominal: PegHoleSet = part or sim.peg_set
    skill = resolve_skill(nominal, skill, mu)
    base = StrategyConfig()
    # the learned skill's Algorithm 1, with the strategy's entry press (the skill's config is
    # the paper's, without one: Table III starts from placed plates)
    stage3 = replace(
        skill.insertion_config if skill else base.stage3,
        seed=seed,
        method=method if skill else "A",
        press_out_n=base.stage3.press_out_n,
        press_out_until_m=base.stage3.press_out_until_m,
        press_out_imc=base.stage3.press_out_imc,
        # stage 3 starts a few mm above the holes (the compensation's return gap), not 0.5 mm
        # as in Table III: the strategy sets this from its gap
        contact_within_m=None,
    )
    mu_star = mu if mu is not None else skill.mu  # type: ignore[union-attr]
    cfg = replace(
        base,
        mu=mu_star,
        stage3=stage3,
        search=replace(base.search, pattern=search),
        jam=jam,
    )
    belief = belief or cell_belief(nominal, skill)
    return ThreeStageStrategy(
        cfg,
        nominal,
        sim.info,
        regressor=skill.regressor if skill else None,
        S=skill.S if skill else None,
        prior=belief.stage1_prior(nominal),
        monitor=monitor,
    )


def resolve_skill(
    peg_set: PegHoleSet, skill: Skill | None = None, mu: float | None = None
) -> Skill | None:
    """The skill the strategy runs with: ``skill`` (checked against the part) or the packaged
    skill of the set's name (checked likewise); None with an explicit ``mu`` (method A).

    Raises:
        ConfigError: the skill was learned on another part, or there is no skill and no μ*.
    """
    if skill is not None:
        check_bundle_part(skill, peg_set)
        return skill
    if skill_available(peg_set.name):
        _check_skill_part(peg_set)
        return load_skill(peg_set.name)
    if mu is None:
        raise ConfigError(
            f"set {peg_set.name!r}: no calibrated friction μ* for this part (no packaged skill "
            "of that name and no --skill): the strategy does not take the spec's nominal "
            f"friction ({peg_set.friction:g}) as μ*; run `multipih commission --set "
            f"<part>.toml --out DIR` and pass --skill DIR"
        )
    return None


def cell_belief(
    peg_set: PegHoleSet, skill: Skill | None = None, spread: TruthSpread | None = None
) -> CellBelief:
    """The cell's belief: :meth:`CellBelief.for_set`, with θ₀ from a commissioned skill's
    bundle when it has one (the packaged skills have none: the set's supported range)."""
    th0 = skill.theta0_deg if skill is not None else None
    return CellBelief.for_set(peg_set, spread, grasp_tilt_deg=th0)


def check_bundle_part(skill: Skill, peg_set: PegHoleSet) -> None:
    """A bundle's skill belongs to the part it was commissioned on: refuse another part."""
    if skill.spec is None:
        _check_skill_part(peg_set)
        return
    try:
        learned = PegHoleSet.from_dict(dict(skill.spec), source="skill spec")
    except Exception as exc:
        raise ConfigError(
            f"--skill: the bundle's spec of {skill.set_name!r} is invalid: {exc}"
        ) from None
    diff = [f for f in _SKILL_FIELDS if getattr(learned, f) != getattr(peg_set, f)]
    if diff:
        raise ConfigError(
            f"--skill: the bundle was commissioned on part {learned.name!r}, and set "
            f"{peg_set.name!r} differs from it in {', '.join(diff)}; commission this part "
            "(`multipih commission`)"
        )


#: the spec fields a packaged skill was learned for (the chamfer is the experiment's choice:
#: ``--chamfer-mm``; names, material and description are text)
_SKILL_FIELDS = (
    "peg_diameter_mm",
    "hole_diameter_mm",
    "peg_length_mm",
    "hole_depth_mm",
    "layout_mm",
    "peg_plate_radius_mm",
    "peg_plate_thickness_mm",
    "hole_plate_radius_mm",
    "friction",
    "density_kg_m3",
    "hull_pair",
)


def _check_skill_part(peg_set: PegHoleSet) -> None:
    """A packaged skill is found by the set's name: refuse it for a spec that only shares the
    name with the packaged set (its GMM and μ* were learned on another part)."""
    try:
        packaged = load_set(peg_set.name)
    except Exception:  # no packaged spec of that name: nothing to compare (a user's skill)
        return
    diff = [f for f in _SKILL_FIELDS if getattr(packaged, f) != getattr(peg_set, f)]
    if diff:
        raise ConfigError(
            f"set {peg_set.name!r}: the packaged skill of that name was learned on the packaged "
            f"{peg_set.name}, and this spec differs from it in {', '.join(diff)}; give the part "
            "its own name and commission it (`multipih commission`)"
        )


def run_episode(
    sim: Sim,
    strategy: ThreeStageStrategy,
    *,
    seed: int,
    deviation: InitialDeviation,
    record: bool = True,
    on_step: Callable[[Observation, ThreeStageStrategy], None] | None = None,
) -> tuple[dict[str, Any], Episode | None]:
    """One full episode. Returns a summary row and the episode (if recorded)."""
    obs = sim.reset(seed, deviation)
    strategy.reset(obs)
    rec = EpisodeRecorder(sim, seed=seed, controller=strategy.config) if record else None
    t0 = time.perf_counter()
    while not sim.done:
        if strategy.finished:
            if strategy.inserted:
                sim.declare_inserted("stage 3 declared the insertion complete")
            else:
                sim.abort(strategy.failure or "strategy finished without inserting")
            break
        cmd = strategy.step(obs)
        obs = sim.step(cmd)
        if rec is not None:
            s_p, branch = strategy.last_s_p
            rec.record(
                obs,
                cmd.delta_pbar if isinstance(cmd, PoseIncrement) else None,
                stage=strategy.stage.value,
                substate=strategy.substate,
                s_p=s_p,
                branch=branch,
            )
        if on_step is not None:
            on_step(obs, strategy)
    wall = time.perf_counter() - t0
    out = sim.outcome
    times = _stage_times(strategy.events, out.t_s)
    row: dict[str, Any] = {
        "set": sim.peg_set.name,
        "seed": seed,
        "success": out.success,
        "outcome": out.kind.value,
        "message": out.message,
        "failed_stage": "" if out.success else _failed_stage(strategy),
        "theta_true_deg": math.degrees(deviation.grasp_tilt_rad),
        "theta_est_deg": (
            math.degrees(strategy.theta_hat_rad)
            if strategy.theta_hat_rad is not None
            else float("nan")
        ),
        "total_time_s": out.t_s,
        # the strategy's own claim vs the truth: when every peg first reached full depth
        "declared_inserted": strategy.inserted,
        "full_depth_t_s": math.nan if sim.full_depth_t_s is None else sim.full_depth_t_s,
        "search_time_s": strategy.search_time_s,
        **{f"{k}_time_s": v for k, v in times.items()},
        "wall_s": wall,
    }
    row["theta_err_deg"] = row["theta_est_deg"] - row["theta_true_deg"]
    episode = None
    if rec is not None:
        for e in strategy.events:
            rec.event(**e)
        episode = rec.finish(out, summary=row)
    return row, episode


def _stage_times(events: list[dict[str, Any]], t_end: float) -> dict[str, float]:
    starts = [(e["name"], e["t_s"]) for e in events if e["kind"] == "stage"]
    out = {"stage1": float("nan"), "stage2": float("nan"), "stage3": float("nan")}
    for i, (name, t) in enumerate(starts):
        t_next = starts[i + 1][1] if i + 1 < len(starts) else t_end
        if name in out:
            # a retry enters a stage again: its time is the sum over its entries
            prev = out[name]
            out[name] = (0.0 if math.isnan(prev) else prev) + (t_next - t)
    return out


def _failed_stage(strategy: ThreeStageStrategy) -> str:
    if strategy.inserted:
        return "stage3"  # a false completion: declared, not true
    for e in reversed(strategy.events):
        if e["kind"] == "abort":
            return str(e["stage"])
    st = strategy.stage
    return st.value if st not in (Stage.DONE, Stage.RETRACT) else "retract"


# -- the experiment ------------------------------------------------------------------------------

_SIMS: dict[tuple[str, str, float | None, float | None], Sim] = {}


def _sim(
    set_name: str, drive: str, chamfer_mm: float | None = None, true_mu: float | None = None
) -> Sim:
    """The simulated cell (cached): the set, optionally with its true friction ``true_mu``."""
    key = (set_name, drive, chamfer_mm, true_mu)
    if key not in _SIMS:
        _SIMS.clear()
        peg_set = load_set(set_name)
        if chamfer_mm is not None:
            peg_set = peg_set.replace(chamfer_mm=float(chamfer_mm))
        if true_mu is not None:
            peg_set = peg_set.replace(friction=float(true_mu))
        _SIMS[key] = Sim(
            peg_set,
            SceneConfig(drive=drive),
            PIPELINE_SIM,
            SensorConfig(),
        )
    return _SIMS[key]


def pipeline_trial(spec: dict[str, Any]) -> dict[str, Any]:
    sim = _sim(spec["set"], spec["drive"], spec.get("chamfer_mm"), spec.get("true_mu"))
    part = _nominal_part(spec)
    rng = np.random.default_rng(spec["seed"])
    spread = TruthSpread(**spec["spread"]) if "spread" in spec else TruthSpread()
    skill = load_bundle(spec["skill"]) if spec.get("skill") else None
    # (a packaged skill has no θ₀ of its own: the default belief, as before bundles)
    belief = cell_belief(part, skill, spread) if skill is not None else None
    scn = draw_scenario(part, rng, spread, belief=belief)
    jam = JamConfig() if spec.get("jam") else None
    strategy = make_strategy(
        sim,
        seed=int(spec["seed"]),
        belief=scn.belief,
        search=spec.get("search", "directed"),
        skill=skill,
        part=part,
        jam=jam,
        # the jam's monitor is the strategy's own (the scorer's below only reads)
        monitor=_monitor_for(sim, spec.get("monitor")) if jam is not None else None,
    )
    # score every stage-1 declaration against the truth (the strategy never sees this)
    declarations: list[dict[str, Any]] = []
    criteria = Stage1Criteria()

    score = _in_loop_monitor(sim, spec.get("monitor"), math.radians(scn.belief.grasp_tilt_deg))

    def on_step(obs: Observation, st: ThreeStageStrategy) -> None:
        if score is not None:
            score(obs, st)
        n = sum(1 for e in st.events if e["kind"] == "constrained_state")
        if n > len(declarations):
            chk = check_truth(
                sim.ground_truth(with_contacts=True), sim.peg_set, sim.info.pair, criteria
            )
            declarations.append({"t_s": obs.t_s, "ok": chk.ok, "why": chk.why})

    row, ep = run_episode(
        sim,
        strategy,
        seed=int(spec["seed"]),
        deviation=scn.truth,
        record=bool(spec["episodes"]),
        on_step=on_step,
    )
    truth = scn.truth
    row.update(
        {
            "scenario": spec.get("scenario", "honest"),
            "theta_belief_deg": scn.belief.grasp_tilt_deg,
            "rot_x_deg": math.degrees(truth.grasp_rot_x_rad),
            "rot_z_deg": math.degrees(truth.grasp_rot_z_rad),
            "offset_x_mm": truth.hole_offset_h_m[0] * 1e3,
            "offset_y_mm": truth.hole_offset_h_m[1] * 1e3,
            "yaw_deg": math.degrees(truth.hole_rot_h_rad[2]),
            "declarations": len(declarations),
            "false_reached": sum(1 for d in declarations if not d["ok"]),
            "declaration_why": ";".join(d["why"] for d in declarations if not d["ok"]),
        }
    )
    if jam is not None:
        row["jam_backoffs"] = strategy.jam_backoffs
    if score is not None:
        row.update(score.row())
    if ep is not None:
        if score is not None:  # the monitor's track in the episode file (format version 2)
            ep = score.attach(ep, source=str(spec.get("monitor")))
        path = Path(spec["out"]) / "episodes" / f"{spec['id']}.npz"
        ep.save(path)
        row["episode_path"] = str(path)
    return row


def _nominal_part(spec: dict[str, Any]) -> PegHoleSet:
    """The spec the cell knows (its nominal friction), with the run's chamfer."""
    part = load_set(spec["set"])
    if spec.get("chamfer_mm") is not None:
        part = part.replace(chamfer_mm=float(spec["chamfer_mm"]))
    return part


def _in_loop_monitor(sim: Sim, monitor: str | None, theta0_rad: float | None = None) -> Any:
    """``--monitor``: the in-loop contact-state monitor and its scorer, or None. ``monitor`` is
    a monitor file, or ``"packaged"`` for the set's packaged one; ``theta0_rad``: the belief's
    grasp tilt (a believed-frame monitor's until stage 2's estimate)."""
    if not monitor:
        return None
    from multipih.experiment.monitoring import InLoopScore

    return InLoopScore(sim, _monitor_for(sim, monitor), theta0_rad=theta0_rad)


def _monitor_for(sim: Sim, monitor: str | None) -> Any:
    """The ``OnlineMonitor`` of ``--monitor`` (a file or ``"packaged"``), or None."""
    if not monitor:
        return None
    from multipih.monitoring.online import OnlineMonitor, packaged_monitor

    path = packaged_monitor(sim.peg_set.name) if monitor == "packaged" else Path(monitor)
    if monitor == "packaged":
        _check_skill_part(sim.peg_set)  # the packaged monitor was trained on the packaged part
    return OnlineMonitor.load(path, sim.info.T_world_h)


def check_monitor(name: str, value: str | None, sets: list[str]) -> str | None:
    """``--monitor`` before anything runs: the packaged monitor of every set exists, or the
    given file loads."""
    if not value:
        return None
    from multipih.monitoring import GMMMonitor
    from multipih.monitoring.online import packaged_monitor

    if value == "packaged":
        for s in sets:
            packaged_monitor(load_set(s).name)
        return value
    path = Path(value)
    if not path.is_file():
        raise ConfigError(f"{name}: expected a monitor file (.npz) or 'packaged', got {value!r}")
    GMMMonitor.load(path)
    return str(path.resolve())


#: what a run writes in its folder (besides ``episodes/``)
OUTPUTS = ("results.jsonl", "settings.json", "summary.json", "pipeline.csv", "pipeline.md")


def add_arguments(p: argparse.ArgumentParser) -> None:
    add_sets_argument(p, default=["Q1", "Q2", "Q3"], what="all in the one --out")
    p.add_argument("--trials", type=int, default=40, help="episodes per set (default 40)")
    p.add_argument("--out", required=True, help="output folder (resumable)")
    p.add_argument(
        "--drive", default="ur5e", choices=["ur5e", "wrist"], help="robot drive (default ur5e)"
    )
    p.add_argument(
        "--processes", type=int, default=None, help="worker processes (default: all cores)"
    )
    p.add_argument(
        "--seed", type=int, default=1000, help="first seed: trial i uses seed + i (default 1000)"
    )
    p.add_argument(
        "--no-episodes",
        action="store_true",
        help="do not write episode files (default: one per trial under <out>/episodes/)",
    )
    p.add_argument(
        "--chamfer-mm",
        type=float,
        default=None,
        help="give the holes this 45° entry chamfer instead of the spec's (Table III used 0.5) "
        "(default: the spec's)",
    )
    p.add_argument(
        "--monitor",
        nargs="?",
        const="packaged",
        default=None,
        metavar="FILE",
        help="run the contact-state monitor in the loop and score it against the truth: a "
        "monitor file from `multipih experiment monitoring`, or none for the set's packaged one "
        "(default: no monitor)",
    )
    p.add_argument(
        "--jam",
        action="store_true",
        help="stage 3's jam detection: back off when the plate presses without going down "
        "short of the bottom (with --monitor, only in the monitor's touch or tilted state; "
        "multipih.monitoring.jam) (default: off)",
    )
    p.add_argument(
        "--skill",
        default=None,
        metavar="DIR",
        help="a skill bundle from `multipih commission` for the one set of --sets "
        "(default: the set's packaged skill)",
    )
    add_friction_spread_argument(p)
    add_spread_arguments(p)
    add_force_new_argument(p)
    add_scheduler_argument(p)


def add_friction_spread_argument(p: argparse.ArgumentParser) -> None:
    """``--friction-spread F``: the cell's true μ drawn around the spec's nominal one."""
    p.add_argument(
        "--friction-spread",
        type=float,
        default=0.0,
        metavar="F",
        help="simulate a cell whose true friction is the spec's nominal μ × U(1 − F, 1 + F), "
        "drawn once per set from --seed (default 0: the spec's μ)",
    )


def run(args: argparse.Namespace) -> int:
    from multipih._validate import check_int_min, check_nonneg, check_range, check_seed

    # refuse bad arguments before anything runs
    check_int_min("--trials", args.trials, 1)
    check_seed("--seed", args.seed)
    if args.processes is not None:
        check_int_min("--processes", args.processes, 1)
    if args.chamfer_mm is not None:
        check_nonneg("--chamfer-mm", args.chamfer_mm)
    args.sets = check_sets("--sets", args.sets)
    skill_dir = getattr(args, "skill", None)
    if skill_dir and len(args.sets) != 1:
        raise ConfigError(f"--skill: expected one set in --sets, got {len(args.sets)}")
    bundle = load_bundle(skill_dir) if skill_dir else None
    f_spread = float(getattr(args, "friction_spread", 0.0))
    check_range("--friction-spread", f_spread, 0.0, 0.5)
    true_mu: dict[str, float | None] = {}
    for s in args.sets:
        ps = load_set(s)  # a bad spec file is refused now, not in every worker
        resolve_skill(ps, bundle)  # and a part without a skill (no μ*) too
        true_mu[s] = cell_friction(ps, args.seed, f_spread)
    out = Path(args.out)
    spread = spread_from_args(args)
    monitor = check_monitor("--monitor", getattr(args, "monitor", None), args.sets)
    specs = [
        {
            "id": f"{s}_{args.drive}_{i:03d}",
            "set": s,
            "drive": args.drive,
            "seed": args.seed + i,
            "episodes": not args.no_episodes,
            "chamfer_mm": args.chamfer_mm,
            "spread": asdict(spread),
            "scenario": args.scenario or "honest",
            "search": args.search,
            "monitor": monitor,
            **({"jam": True} if getattr(args, "jam", False) else {}),
            "out": str(out),
            **({"skill": str(Path(skill_dir).resolve())} if skill_dir else {}),
            **({"true_mu": true_mu[s]} if true_mu[s] is not None else {}),
        }
        for i in range(args.trials)  # trial-major: an interrupted run covers every set
        for s in args.sets
    ]
    t0 = time.perf_counter()
    settings = {
        "experiment": "pipeline",
        "drive": args.drive,
        "seed": args.seed,
        "chamfer_mm": args.chamfer_mm,
        "spread": asdict(spread),
        "scenario": args.scenario or "honest",
        "search": args.search,
    }
    if monitor:  # (absent when off: folders made before the option resume as they were)
        settings["monitor"] = monitor
    if getattr(args, "jam", False):  # likewise
        settings["jam"] = asdict(JamConfig())
    if bundle is not None and skill_dir:  # likewise: the bundle's content, not only its path
        settings["skill"] = {"path": str(Path(skill_dir).resolve()), **skill_digest(skill_dir)}
    if f_spread:
        settings["friction_spread"] = f_spread
        settings["true_mu"] = true_mu
    rows = run_trials(
        pipeline_trial,
        specs,
        out,
        processes=args.processes,
        scheduler=check_scheduler("--scheduler", getattr(args, "scheduler", None)),
        label=f"pipeline ({len(args.sets)} set{'s' if len(args.sets) > 1 else ''} × "
        f"{args.trials} episodes)",
        settings=settings,
        force_new=getattr(args, "force_new", False),
    )
    # keyed by the set's name, as its rows are (a spec file's path is not its name)
    summary = summarise(rows, [load_set(s).name for s in args.sets])
    summary["_run"] = {
        # a resumed run's call is short: the trials' own wall times say what the run cost
        "wall_s_this_call": time.perf_counter() - t0,
        "trial_wall_s_sum": float(sum(float(r.get("wall_s", 0.0)) for r in rows)),
        "revision": git_revision(),
        "drive": args.drive,
        "trials": args.trials,
        "spread": asdict(spread),
        "scenario": args.scenario or "honest",
        "search": args.search,
        "seed": args.seed,
    }
    write_tables(out, rows, summary)
    files: list[Path | str] = list(existing(out, OUTPUTS))
    n_ep = sum(1 for r in rows if r.get("episode_path"))
    if n_ep:
        files.append(f"{out / 'episodes'}/ ({n_ep} episode files)")
    print_report([out / "pipeline.md"], files)
    print(json_text(summary, sort_keys=True))
    return 0


def summarise(rows: list[dict[str, Any]], sets: list[str]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for s in sets:
        rs = [r for r in rows if r.get("set") == s]
        ok = [r for r in rs if r.get("success")]
        err = np.array(
            [
                abs(r["theta_err_deg"])
                for r in rs
                if math.isfinite(r.get("theta_err_deg", float("nan")))
            ]
        )
        t = np.array([r["total_time_s"] for r in ok])
        fails: dict[str, int] = {}
        for r in rs:
            if not r.get("success"):
                key = f"{r.get('failed_stage', '?')}: {r.get('outcome', r.get('error', '?'))}"
                fails[key] = fails.get(key, 0) + 1
        entry: dict[str, Any] = {
            "trials": len(rs),
            "successes": len(ok),
            "success_rate": len(ok) / len(rs) if rs else float("nan"),
            "cycle_time_mean_s": float(t.mean()) if t.size else float("nan"),
            "cycle_time_std_s": float(t.std()) if t.size else float("nan"),
            "cycle_time_min_s": float(t.min()) if t.size else float("nan"),
            "theta_mae_deg": float(err.mean()) if err.size else float("nan"),
            "theta_max_deg": float(err.max()) if err.size else float("nan"),
            "failures": fails,
            "false_reached": sum(int(r.get("false_reached", 0)) for r in rs),
            "stage1_force_limit": sum(
                1
                for r in rs
                if r.get("failed_stage") == "stage1" and r.get("outcome") == "force_limit"
            ),
            # the measured completion rule against the truth
            "false_completion": sum(1 for r in rs if r.get("outcome") == "false_completion"),
            "undeclared_full_depth": sum(
                1
                for r in rs
                if not r.get("declared_inserted")
                and math.isfinite(float(r.get("full_depth_t_s", math.nan)))
            ),
            "full_depth_time_mean_s": _mean([r.get("full_depth_t_s", math.nan) for r in ok]),
            "declare_lag_mean_s": _mean(
                [r["total_time_s"] - r.get("full_depth_t_s", math.nan) for r in ok]
            ),
            "declare_lag_max_s": _max(
                [r["total_time_s"] - r.get("full_depth_t_s", math.nan) for r in ok]
            ),
            "search_time_mean_s": float(np.mean([r.get("search_time_s", 0.0) for r in ok]))
            if ok
            else float("nan"),
        }
        if any("monitor_agreement" in r for r in rs):
            entry["monitor_agreement_mean"] = _mean([r.get("monitor_agreement") for r in rs])
            entry["monitor_agreement_min"] = _min([r.get("monitor_agreement") for r in rs])
            entry["monitor_stage_conflict_mean"] = _mean(
                [r.get("monitor_stage_conflict") for r in rs]
            )
            entry["monitor_us_median"] = _mean([r.get("monitor_us_median") for r in rs])
            entry["monitor_us_max"] = _max([r.get("monitor_us_max") for r in rs])
        if any("jam_backoffs" in r for r in rs):  # --jam: how often it backed off, and then
            backed = [r for r in rs if int(r.get("jam_backoffs", 0)) > 0]
            entry["jam_backoffs"] = sum(int(r.get("jam_backoffs", 0)) for r in rs)
            entry["jam_episodes"] = len(backed)
            entry["jam_episodes_inserted"] = sum(1 for r in backed if r.get("success"))
        for st in ("stage1", "stage2", "stage3"):
            v = np.array(
                [
                    r[f"{st}_time_s"]
                    for r in ok
                    if math.isfinite(r.get(f"{st}_time_s", float("nan")))
                ]
            )
            entry[f"{st}_time_mean_s"] = float(v.mean()) if v.size else float("nan")
            entry[f"{st}_time_std_s"] = float(v.std()) if v.size else float("nan")
        out[s] = entry
    return out


def _finite(values: list[Any]) -> np.ndarray:
    a = np.array([float(v) for v in values], dtype=float)
    return a[np.isfinite(a)]


def _mean(values: list[Any]) -> float:
    a = _finite(values)
    return float(a.mean()) if a.size else float("nan")


def _max(values: list[Any]) -> float:
    a = _finite(values)
    return float(a.max()) if a.size else float("nan")


def _min(values: list[Any]) -> float:
    a = _finite(values)
    return float(a.min()) if a.size else float("nan")


def write_tables(out: Path, rows: list[dict[str, Any]], summary: dict[str, Any]) -> None:
    out.mkdir(parents=True, exist_ok=True)
    (out / "summary.json").write_text(
        json_text(summary, indent=1, sort_keys=True), encoding="utf-8"
    )
    keys = sorted({k for r in rows for k in r if k != "traceback"})
    with (out / "pipeline.csv").open("w", newline="", encoding="utf-8") as fh:
        w = csv.DictWriter(fh, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in keys})
    lines = [
        "| set | SR | cycle time mean ± std (min) [s] | truth at full depth [s] | stage 1 "
        "| of which search | stage 2 | stage 3 | θ MAE (max) [°] | false reached "
        "| false completion | failures |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for s, e in summary.items():
        if s.startswith("_"):
            continue
        lines.append(
            f"| {s} | {e['successes']}/{e['trials']} | {e['cycle_time_mean_s']:.2f} ± "
            f"{e['cycle_time_std_s']:.2f} ({e['cycle_time_min_s']:.2f}) | "
            f"{e.get('full_depth_time_mean_s', float('nan')):.2f} | "
            f"{e['stage1_time_mean_s']:.2f} | {e.get('search_time_mean_s', float('nan')):.2f} | "
            f"{e['stage2_time_mean_s']:.2f} | {e['stage3_time_mean_s']:.2f} | "
            f"{e['theta_mae_deg']:.2f} ({e['theta_max_deg']:.2f}) | {e.get('false_reached', 0)} | "
            f"{e.get('false_completion', 0)} | "
            f"{'; '.join(f'{k} ×{v}' for k, v in e['failures'].items()) or '—'} |"
        )
    mon = [
        (s, e)
        for s, e in summary.items()
        if not s.startswith("_") and "monitor_agreement_mean" in e
    ]
    if mon:
        lines += [
            "",
            "The contact-state monitor in the loop (`--monitor`), scored every 5th step against "
            "the simulator's label:",
            "",
            "| set | agreement mean (worst episode) | steps outside the stage's states "
            "| per-step cost median / max [µs] |",
            "|---|---|---|---|",
        ]
        for s, e in mon:
            lines.append(
                f"| {s} | {100 * e['monitor_agreement_mean']:.1f} % "
                f"({100 * e['monitor_agreement_min']:.1f} %) | "
                f"{100 * e['monitor_stage_conflict_mean']:.1f} % | "
                f"{e['monitor_us_median']:.0f} / {e['monitor_us_max']:.0f} |"
            )
    jam = [(s, e) for s, e in summary.items() if not s.startswith("_") and "jam_backoffs" in e]
    if jam:
        lines += [
            "",
            "Stage 3's jam detection (`--jam`): back-offs, the episodes with one, and of those the "
            "inserted:",
            "",
            "| set | back-offs | episodes with a back-off | of which inserted |",
            "|---|---|---|---|",
        ]
        for s, e in jam:
            lines.append(
                f"| {s} | {e['jam_backoffs']} | {e['jam_episodes']} | "
                f"{e['jam_episodes_inserted']} |"
            )
    (out / "pipeline.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
