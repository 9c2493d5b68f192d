"""Episode files: everything of one episode, to replay it, view it and reproduce it.

Format (``.npz``, compressed; version 2 — version 1 files load too) — documented in
``docs/episode.md``:

- ``meta``: a JSON string with ``format = "multipih.episode"``, ``version``, ``created``,
  ``package_version``, ``git_revision``, ``seed``, ``set`` (the spec as a dict), ``setup`` (scene,
  sim and sensor configs), ``deviation`` (the ground-truth unknowns), ``controller`` (configs),
  ``outcome`` (kind, t_s, message), ``stages`` (name, t_start_s, t_end_s), ``events`` (estimates
  and other decisions: t_s, kind, values), ``stage_names``, ``substate_names``, ``n_pegs``,
  ``joint_names``, ``peg_plate_pose`` / ``hole_plate_pose`` (the model's body pose at reset, 7
  numbers each), and ``mjcf`` (the scene, so a viewer rebuilds it exactly).
- arrays, one row per control step (N steps): ``t_s (N,)``, ``wrench_pbar (N, 6)`` (the
  observation), ``pos_world_pbar (N, 3)``, ``quat_world_pbar (N, 4)`` (the measured nominal peg
  frame), ``q (N, nq)``, ``command (N, 6)`` (the increment in {p̄}, or the target's change),
  ``stage (N,)`` and ``substate (N,)`` (indices into the name lists), ``s_p (N,)`` (NaN when not
  in stage 3), ``branch (N,)`` (−1 none, 0 impedance, 1 GMR), and ground truth for scoring:
  ``gt_depth_m (N, n_pegs)``, ``gt_pos_h_p (N, 3)``, ``gt_rotvec_h_p (N, 3)`` (true peg frame in
  the true hole frame), ``gt_wrench_pbar (N, 6)`` (noise-free), ``contact_count (N,)``,
  ``contact_pos (N, K, 3)`` and ``contact_force (N, K, 3)`` (the K largest contacts, float32).
- version 2, optional: the in-loop contact-state monitor's track (:meth:`Episode.with_monitor`),
  ``monitor_state (N,)`` (int8, an index into ``meta["monitor"]["states"]``) and
  ``monitor_proba (N, n_states)`` (float32, the posterior), with ``meta["monitor"]``: the state
  names, where the monitor came from and its scores in the episode (agreement with the true
  label, steps outside the strategy's stage, cost per step). A file without them had no monitor.
"""

from __future__ import annotations

import datetime
import subprocess
import zipfile
import zlib
from dataclasses import asdict, dataclass, is_dataclass
from pathlib import Path
from typing import Any

import numpy as np

from multipih import __version__
from multipih.exceptions import DataFormatError
from multipih.experiment.runner import decode_record, encode_record
from multipih.sim import Observation, Outcome, Sim
from multipih.sim._floats import quat_from_matrix_f, so3_log_f

FORMAT = "multipih.episode"
VERSION = 2
#: the versions :meth:`Episode.load` reads (1: no monitor track)
READABLE_VERSIONS = (1, 2)
MAX_CONTACTS = 16

#: what reading a damaged .npz raises: a cut or foreign zip, damaged deflate data (zlib.error),
#: a bad CRC, a bad array header or bad JSON (ValueError), a missing member (KeyError)
READ_ERRORS: tuple[type[BaseException], ...] = (
    zipfile.BadZipFile,
    zlib.error,
    EOFError,
    OSError,
    ValueError,
    KeyError,
)

ARRAYS: dict[str, tuple[int | str, ...]] = {
    "t_s": ("N",),
    "wrench_pbar": ("N", 6),
    "pos_world_pbar": ("N", 3),
    "quat_world_pbar": ("N", 4),
    "q": ("N", "nq"),
    "command": ("N", 6),
    "stage": ("N",),
    "substate": ("N",),
    "s_p": ("N",),
    "branch": ("N",),
    "gt_depth_m": ("N", "n_pegs"),
    "gt_pos_h_p": ("N", 3),
    "gt_rotvec_h_p": ("N", 3),
    "gt_wrench_pbar": ("N", 6),
    "contact_count": ("N",),
    "contact_pos": ("N", MAX_CONTACTS, 3),
    "contact_force": ("N", MAX_CONTACTS, 3),
}


#: version 2's optional monitor track (:meth:`Episode.with_monitor`)
MONITOR_ARRAYS = ("monitor_state", "monitor_proba")

#: the float64 arrays of a step, in the order of the recorder's one row per step
_FLOAT_ROW = (
    "t_s",
    "wrench_pbar",
    "pos_world_pbar",
    "quat_world_pbar",
    "q",
    "command",
    "s_p",
    "gt_depth_m",
    "gt_pos_h_p",
    "gt_rotvec_h_p",
    "gt_wrench_pbar",
)
_ZERO6 = np.zeros(6)

#: stored types of the arrays that are not float64
_DTYPES: dict[str, type] = {
    "stage": np.int16,
    "substate": np.int16,
    "branch": np.int8,
    "contact_count": np.int32,
    "contact_pos": np.float32,
    "contact_force": np.float32,
}


def git_revision() -> str:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            cwd=Path(__file__).resolve().parent,
        )
        return out.stdout.strip() or "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def to_jsonable(obj: Any) -> Any:
    """Dataclasses, numpy values and tuples to plain JSON values."""
    if is_dataclass(obj) and not isinstance(obj, type):
        return {k: to_jsonable(v) for k, v in asdict(obj).items()}
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if hasattr(obj, "value") and hasattr(obj, "name") and not isinstance(obj, (int, float, str)):
        return obj.value  # enums
    return obj


@dataclass
class Episode:
    """A loaded (or recorded) episode: metadata and per-step arrays."""

    meta: dict[str, Any]
    arrays: dict[str, np.ndarray]

    @property
    def n_steps(self) -> int:
        return int(self.arrays["t_s"].shape[0])

    @property
    def outcome(self) -> dict[str, Any]:
        return dict(self.meta.get("outcome", {}))

    @property
    def success(self) -> bool:
        return self.outcome.get("kind") == "success"

    def __getitem__(self, key: str) -> np.ndarray:
        return self.arrays[key]

    def save(self, path: str | Path) -> Path:
        p = Path(path)
        if p.suffix != ".npz":
            p = p.with_suffix(".npz")
        p.parent.mkdir(parents=True, exist_ok=True)
        tmp = p.with_name(p.name + ".part")
        with tmp.open("wb") as fh:
            # valid JSON (no NaN tokens), read back exactly (runner.encode_record)
            meta = encode_record(self.meta)
            payload: dict[str, Any] = {"meta": np.array(meta), **self.arrays}
            np.savez_compressed(fh, **payload)
        tmp.replace(p)  # atomic: a reader never sees half a file
        return p

    @classmethod
    def load(cls, path: str | Path) -> Episode:
        p = Path(path)
        if not p.is_file():
            raise DataFormatError(f"episode file: expected an existing .npz file, got {str(p)!r}")
        try:
            with np.load(p, allow_pickle=False) as z:
                files = set(z.files)
                if "meta" not in files:
                    raise DataFormatError(f"{p}: not a multipih episode (no 'meta' entry)")
                meta = decode_record(str(z["meta"]))
                arrays = {k: z[k] for k in files if k != "meta"}
        except DataFormatError:
            raise
        except READ_ERRORS as exc:
            raise DataFormatError(
                f"{p}: damaged, truncated or not an episode file ({type(exc).__name__}: {exc})"
            ) from None
        if not isinstance(meta, dict) or meta.get("format") != FORMAT:
            raise DataFormatError(
                f"{p}: expected format {FORMAT!r}, "
                f"got {meta.get('format') if isinstance(meta, dict) else meta!r}"
            )
        if meta.get("version") not in READABLE_VERSIONS:
            raise DataFormatError(
                f"{p}: expected version {' or '.join(map(str, READABLE_VERSIONS))}, "
                f"got {meta.get('version')!r}"
            )
        ep = cls(meta, arrays)
        ep.validate(str(p))
        return ep

    def validate(self, source: str = "episode") -> None:
        missing = [k for k in ARRAYS if k not in self.arrays]
        if missing:
            raise DataFormatError(f"{source}: missing arrays {missing}")
        n = self.arrays["t_s"].shape[0]
        dims = {
            "N": n,
            "nq": len(self.meta.get("joint_names", [])),
            "n_pegs": self.meta.get("n_pegs"),
        }
        for k, shape in ARRAYS.items():
            want = tuple(dims[s] if isinstance(s, str) else s for s in shape)
            got = self.arrays[k].shape
            if got != want:
                raise DataFormatError(f"{source}: array {k!r}: expected shape {want}, got {got}")
        for key in ("outcome", "stages", "events", "stage_names", "substate_names", "mjcf", "seed"):
            if key not in self.meta:
                raise DataFormatError(f"{source}: meta has no {key!r}")
        has = [k for k in MONITOR_ARRAYS if k in self.arrays]
        if has:
            mon = self.meta.get("monitor")
            states = mon.get("states") if isinstance(mon, dict) else None
            if len(has) != len(MONITOR_ARRAYS) or not isinstance(states, list) or not states:
                raise DataFormatError(
                    f"{source}: a monitor track needs {list(MONITOR_ARRAYS)} and meta "
                    f"'monitor' with its 'states', got arrays {has} and meta {mon!r}"
                )
            want_s, want_p = (n,), (n, len(states))
            if self.arrays["monitor_state"].shape != want_s:
                raise DataFormatError(
                    f"{source}: array 'monitor_state': expected shape {want_s}, "
                    f"got {self.arrays['monitor_state'].shape}"
                )
            if self.arrays["monitor_proba"].shape != want_p:
                raise DataFormatError(
                    f"{source}: array 'monitor_proba': expected shape {want_p}, "
                    f"got {self.arrays['monitor_proba'].shape}"
                )
            st = self.arrays["monitor_state"]
            if st.size and (int(st.min()) < -1 or int(st.max()) >= len(states)):
                raise DataFormatError(
                    f"{source}: array 'monitor_state': expected indices in [-1, "
                    f"{len(states) - 1}], got [{int(st.min())}, {int(st.max())}]"
                )

    @property
    def has_monitor(self) -> bool:
        return "monitor_state" in self.arrays

    def with_monitor(
        self,
        states: np.ndarray,
        proba: np.ndarray,
        state_names: list[str],
        **info: Any,
    ) -> Episode:
        """This episode with the in-loop monitor's track (one reading per control step: the
        state index, −1 for none, and the posterior over ``state_names``); ``info`` goes into
        ``meta["monitor"]`` beside the names (source, scores). Validated."""
        meta = {**self.meta, "version": VERSION, "monitor": {"states": list(state_names)}}
        meta["monitor"].update(to_jsonable(info))
        arrays = {
            **self.arrays,
            "monitor_state": np.asarray(states, dtype=np.int8).reshape(-1),
            "monitor_proba": np.asarray(proba, dtype=np.float32),
        }
        ep = Episode(meta, arrays)
        ep.validate("monitor track")
        return ep


class EpisodeRecorder:
    """Collects one episode step by step; ``finish(...)`` returns the :class:`Episode`."""

    def __init__(
        self, sim: Sim, *, seed: int | None, controller: Any = None, record_contacts: bool = True
    ) -> None:
        self.sim = sim
        self.seed = seed
        self.controller = controller
        self.record_contacts = record_contacts
        self.stage_names: list[str] = []
        self.substate_names: list[str] = []
        self.stages: list[dict[str, Any]] = []
        self.events: list[dict[str, Any]] = []
        # preallocated rows, doubled when full; finish() keeps the first _n
        self._dims = {"nq": len(sim.info.arm_joints), "n_pegs": sim.peg_set.n_pegs}
        self._n = 0
        self._cap = 0
        self._buf: dict[str, np.ndarray] = {}
        self._cols: dict[str, tuple[int, int]] = {}
        self._width = 0
        self._rows = np.zeros((0, 0))
        self._grow(4096)
        m = sim.model
        self._plate_pose = [
            *m.body_pos[sim._bid_plate].tolist(),
            *m.body_quat[sim._bid_plate].tolist(),
        ]
        self._holes_pose = [
            *m.body_pos[sim._bid_holes].tolist(),
            *m.body_quat[sim._bid_holes].tolist(),
        ]

    @staticmethod
    def _index(names: list[str], name: str) -> int:
        if name not in names:
            names.append(name)
        return names.index(name)

    def _dim(self, s: int | str) -> int:
        return self._dims[s] if isinstance(s, str) else s

    def _grow(self, cap: int) -> None:
        """Room for ``cap`` rows (the rows so far kept)."""
        n = self._n
        if not self._cols:
            width = 0
            for k in _FLOAT_ROW:
                size = int(np.prod([self._dim(s) for s in ARRAYS[k][1:]], dtype=int))
                self._cols[k] = (width, width + size)
                width += size
            self._width = width
        rows = np.zeros((cap, self._width))
        if n:
            rows[:n] = self._rows[:n]
        self._rows = rows
        for k in ARRAYS:
            if k in self._cols:
                continue
            dims = tuple(self._dim(s) for s in ARRAYS[k][1:])
            arr: np.ndarray = np.zeros((cap, *dims), dtype=_DTYPES.get(k, np.float64))
            if n:
                arr[:n] = self._buf[k][:n]
            self._buf[k] = arr
        self._cap = cap

    def record(
        self,
        obs: Observation,
        command: np.ndarray | None = None,
        *,
        stage: str = "",
        substate: str = "",
        s_p: float = float("nan"),
        branch: int = -1,
    ) -> None:
        """Add one control step (the observation after it and the command that led to it).

        The truth is the simulator's state now (:meth:`Sim.step_truth`, what the step already
        computed; the same numbers as ``ground_truth()``). The float64 arrays of a step go into
        one preallocated row (one copy), the others into their own preallocated arrays."""
        i = self._n
        if i == self._cap:
            self._grow(2 * self._cap)
        b = self._buf
        si = self._index(self.stage_names, stage)
        stages = self.stages
        if not stages or stages[-1]["name"] != stage:
            if stages:
                stages[-1]["t_end_s"] = obs.t_s
            stages.append({"name": stage, "t_start_s": obs.t_s, "t_end_s": obs.t_s})
        stages[-1]["t_end_s"] = obs.t_s
        T = obs.T_world_pbar
        gt = self.sim.step_truth()
        T_h_p = gt.T_h_p
        # the order of _FLOAT_ROW
        self._rows[i] = np.concatenate(
            (
                (obs.t_s,),
                obs.wrench_pbar,
                T[:3, 3],
                quat_from_matrix_f(T[:3, :3]),
                obs.q,
                _ZERO6 if command is None else command,
                (s_p,),
                gt.peg_depth_m,
                T_h_p[:3, 3],
                so3_log_f(T_h_p[:3, :3]),
                gt.wrench_true_pbar,
            )
        )
        b["stage"][i] = si
        b["substate"][i] = self._index(self.substate_names, substate)
        b["branch"][i] = branch
        if self.record_contacts:
            b["contact_count"][i] = self.sim.largest_contacts(
                MAX_CONTACTS, b["contact_pos"][i], b["contact_force"][i]
            )
        self._n = i + 1

    def event(self, t_s: float, kind: str, **values: Any) -> None:
        """A decision or estimate (e.g. ``kind="tilt_estimate", theta_rad=...``)."""
        self.events.append({"t_s": float(t_s), "kind": kind, **to_jsonable(values)})

    def finish(self, outcome: Outcome, **extra_meta: Any) -> Episode:
        sim = self.sim
        n = self._n
        arrays: dict[str, np.ndarray] = {}
        for k, shape in ARRAYS.items():
            if k in self._cols:
                a, b = self._cols[k]
                dims = tuple(self._dim(s) for s in shape[1:])
                arrays[k] = self._rows[:n, a:b].reshape((n, *dims)).copy()
            else:
                arrays[k] = self._buf[k][:n].copy()
        meta: dict[str, Any] = {
            "format": FORMAT,
            "version": VERSION,
            "created": datetime.datetime.now(datetime.UTC).isoformat(timespec="seconds"),
            "package_version": __version__,
            "git_revision": git_revision(),
            "seed": self.seed,
            "set": sim.peg_set.to_dict(),
            "setup": {
                "scene": to_jsonable(sim.setup.scene),
                "sim": to_jsonable(sim.setup.sim),
                "sensor": to_jsonable(sim.setup.sensor),
            },
            "deviation": to_jsonable(sim.ground_truth().deviation),
            "controller": to_jsonable(self.controller),
            "outcome": {"kind": outcome.kind.value, "t_s": outcome.t_s, "message": outcome.message},
            "stages": self.stages,
            "events": self.events,
            "stage_names": self.stage_names,
            "substate_names": self.substate_names,
            "n_pegs": sim.peg_set.n_pegs,
            "pair": list(sim.info.pair),
            "joint_names": list(sim.info.arm_joints),
            "peg_plate_pose": self._plate_pose,
            "hole_plate_pose": self._holes_pose,
            "n_steps": n,
            "mjcf": sim.mjcf,
            **to_jsonable(extra_meta),
        }
        ep = Episode(meta, arrays)
        ep.validate()
        return ep


def episode_files(path: str | Path) -> list[Path]:
    """Episode files at a path: the file itself, or the ``*.npz`` in a folder (recursively)."""
    p = Path(path)
    if p.is_file():
        return [p]
    if p.is_dir():
        return sorted(q for q in p.rglob("*.npz") if q.is_file())
    raise DataFormatError(f"episodes: expected an episode file or a folder, got {str(p)!r}")


__all__ = [
    "ARRAYS",
    "FORMAT",
    "MONITOR_ARRAYS",
    "READABLE_VERSIONS",
    "READ_ERRORS",
    "VERSION",
    "Episode",
    "EpisodeRecorder",
    "episode_files",
    "git_revision",
]
