"""A parallel, resumable trial runner.

Every trial has a unique string id and a JSON-serialisable spec. Results are appended, one JSON
line per finished trial, to ``results.jsonl`` in the output folder as they finish, so an
interrupted run loses nothing it finished: rerunning skips the ids already there and repeats
none. A trial function must be a module-level function (it runs in worker processes) taking the
spec dict and returning a JSON-serialisable dict; an exception inside a trial is recorded as that
trial's failure (``"error"`` key), never lost and never raised through the runner.

Progress goes to stderr on a terminal and is quiet otherwise (no carriage-return spam in logs).

**Where the trials run.** By default in a local process pool (``processes``). With
``scheduler`` they run on a Dask ``distributed`` cluster instead — ``"local"`` starts a
``LocalCluster`` on loopback (127.0.0.1) with ``processes`` single-threaded worker processes; a
``"tcp://host:8786"`` address uses a running scheduler (docs/cluster.md has the two-machine
recipe). The results file, the trial ids and the seeds are the same either way, so the results
are too (tested), and an interrupted cluster run resumes like a pool run. A worker that dies
under a trial is recorded as that trial's error (``"error"``, ``"error_kind": "worker"``),
never lost. Every worker — pool or cluster — limits BLAS/OpenMP to one thread (threadpoolctl):
on a loaded 2-core machine BLAS threads made one GMM fit 10× slower.
"""

from __future__ import annotations

import concurrent.futures as cf
import json
import multiprocessing as mp
import os
import sys
import time
import traceback
from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Any

from multipih.exceptions import ConfigError, DataFormatError
from multipih.experiment.options import json_safe

TrialFn = Callable[[dict[str, Any]], dict[str, Any]]
RESULTS = "results.jsonl"
SETTINGS = "settings.json"


def _normal(settings: dict[str, Any]) -> dict[str, Any]:
    out = json.loads(json.dumps(settings, sort_keys=True, default=_json_default))
    if not isinstance(out, dict):
        raise ConfigError(f"settings: expected a dict, got {type(settings).__name__}")
    return out


def settings_hash(settings: dict[str, Any]) -> str:
    """A short hash of the settings (sorted JSON)."""
    import hashlib

    text = json.dumps(_normal(settings), sort_keys=True)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:16]


def code_fingerprint() -> str:
    """A short hash of the installed package's code and data (every file under ``multipih/``
    but caches): two runs with the same fingerprint ran the same code. Stored with every run's
    settings, so that a folder started with other code is not resumed into a mix of two
    versions."""
    import hashlib

    root = Path(__file__).resolve().parent.parent
    h = hashlib.sha256()
    for f in sorted(root.rglob("*")):
        if not f.is_file() or "__pycache__" in f.parts or f.suffix == ".pyc":
            continue
        h.update(f.relative_to(root).as_posix().encode("utf-8") + b"\0")
        h.update(f.read_bytes() + b"\0")
    return h.hexdigest()[:16]


def add_force_new_argument(parser: Any) -> None:
    """The ``--force-new`` flag every experiment has (see :func:`check_settings`)."""
    parser.add_argument(
        "--force-new",
        action="store_true",
        help="start over in an output folder made with other settings (old files kept aside)",
    )


#: argparse fields that never change a trial's result: where it goes, how fast, how many
_NOT_SETTINGS = (
    "out",
    "processes",
    "scheduler",
    "trials",
    "force_new",
    "func",
    "command",
    "experiment",
)


def settings_from_args(args: Any, exclude: tuple[str, ...] = ()) -> dict[str, Any]:
    """The settings of a run from its parsed arguments (paths as text), without the fields
    that do not change results (output folder, process count, trial count)."""
    out: dict[str, Any] = {}
    for k, v in sorted(vars(args).items()):
        if k in _NOT_SETTINGS or k in exclude or callable(v):
            continue
        out[k] = _path_setting(v) if isinstance(v, Path) else v
    return out


def _path_setting(p: Path) -> str:
    """A path as a setting: relative to the checkout when inside it (a default such as
    ``<checkout>/demos`` must not make a clone elsewhere a different setting), else absolute."""
    root = Path(__file__).resolve().parents[2]
    full = p.resolve()
    try:
        return full.relative_to(root).as_posix()
    except ValueError:
        return str(full)


def check_settings(
    out_dir: str | Path, settings: dict[str, Any], *, force_new: bool = False
) -> None:
    """Refuse to resume a folder made with other settings; record them in a fresh one.

    A folder with results but no ``settings.json`` was made by an older multipih and is refused
    too (its settings are unknown). ``force_new`` moves the old results and settings aside
    (``results.<time>.jsonl``) and starts over.
    """
    out = Path(out_dir)
    if out.exists() and not out.is_dir():
        raise ConfigError(f"out: expected a folder, got the file {str(out)!r}")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(f"out: cannot create the folder {str(out)!r}: {exc}") from None
    now = _normal(settings)
    if "code" not in now:
        # the code is a setting like any other: a resume with changed code would mix versions
        now["code"] = code_fingerprint()
    f, res = out / SETTINGS, out / RESULTS
    if force_new:
        stamp = time.strftime("%Y%m%dT%H%M%S")
        for p in (f, res):
            if p.exists():
                p.rename(p.with_name(f"{p.stem}.{stamp}{p.suffix}"))
    if f.is_file():
        try:
            old = json.loads(f.read_text(encoding="utf-8")).get("settings", {})
        except (json.JSONDecodeError, UnicodeDecodeError, AttributeError):
            raise DataFormatError(f"{f}: not a settings file") from None
        if old != now:
            keys = sorted(set(old) | set(now))
            diff = [
                f"{k}: stored {old.get(k)!r}, now {now.get(k)!r}"
                for k in keys
                if old.get(k) != now.get(k)
            ]
            why = ""
            if old.get("code") != now.get("code"):
                why = (
                    " — 'code' is the fingerprint of the multipih package (runner."
                    "code_fingerprint): the package changed since this folder was started, and "
                    "its finished trials came from the old code"
                )
            raise ConfigError(
                f"{out}: made with other settings ({'; '.join(diff)}){why}; resume with the "
                "same settings and code, choose a fresh --out, or pass --force-new to start over"
            )
        return
    if res.is_file() and res.stat().st_size > 0:
        raise ConfigError(
            f"{out}: has results but no {SETTINGS} (made by an older version): their settings "
            "are unknown; choose a fresh --out or pass --force-new to start over"
        )
    from multipih.experiment.episode import git_revision

    record = {"settings": now, "hash": settings_hash(now), "revision": git_revision()}
    f.write_text(json.dumps(record, indent=1, sort_keys=True) + "\n", encoding="utf-8")


#: the key of a results line listing its non-finite numbers (``encode_record``)
NONFINITE_KEY = "_nonfinite"


def encode_record(rec: dict[str, Any]) -> str:
    """One line of ``results.jsonl``: valid JSON (RFC 8259, no NaN tokens). A non-finite number
    is ``null`` where it stood, and the line's ``"_nonfinite"`` lists where and which (``{"at":
    ["full_depth_t_s"], "value": "nan"}``), so that :func:`decode_record` gives the record back
    exactly — a ``null`` that was ``None`` stays ``None``."""
    found: list[dict[str, Any]] = []
    plain = json_safe(rec, found)
    if NONFINITE_KEY in plain:
        raise ConfigError(f"trial record: the key {NONFINITE_KEY!r} is reserved")
    if found:
        plain[NONFINITE_KEY] = found
    return json.dumps(plain, sort_keys=True, allow_nan=False)


def decode_record(line: str) -> dict[str, Any]:
    """A line of ``results.jsonl`` back as the record that was written (non-finite numbers
    restored from ``"_nonfinite"``); the NaN tokens of files written before are read too."""
    rec = json.loads(line)
    if not isinstance(rec, dict):
        return rec  # type: ignore[no-any-return]  # load_results names the line
    for item in rec.pop(NONFINITE_KEY, None) or []:
        try:
            *head, last = item["at"]
            node = rec
            for k in head:
                node = node[k]
            node[last] = float(item["value"])
        except (KeyError, IndexError, TypeError, ValueError):
            raise json.JSONDecodeError(f"bad {NONFINITE_KEY} entry {item!r}", line, 0) from None
    return rec


def load_results(out_dir: str | Path) -> dict[str, dict[str, Any]]:
    """Finished trials by id. A last line cut by an interruption is ignored (and rewritten)."""
    path = Path(out_dir) / RESULTS
    done: dict[str, dict[str, Any]] = {}
    if not path.is_file():
        return done
    data = path.read_bytes()
    raw = data.split(b"\n")
    cut_last = not data.endswith(b"\n")  # the last line was being written when interrupted
    for i, chunk in enumerate(raw):
        last = i == len(raw) - 1
        try:
            line = chunk.decode("utf-8")
        except UnicodeDecodeError:
            if last and cut_last:
                break  # an interrupted write can split a multi-byte character
            raise DataFormatError(f"{path}: line {i + 1} is not UTF-8 text") from None
        if not line.strip():
            continue
        try:
            rec = decode_record(line)
        except json.JSONDecodeError:
            if last and cut_last:
                break  # a line cut by an interruption: that trial runs again
            raise DataFormatError(f"{path}: line {i + 1} is not JSON") from None
        if not isinstance(rec, dict) or "id" not in rec:
            raise DataFormatError(f"{path}: line {i + 1} has no trial id")
        done[str(rec["id"])] = rec
    return done


def _repair(path: Path) -> None:
    """Drop a trailing partial line so appends start on a fresh line."""
    if not path.is_file():
        return
    data = path.read_bytes()
    if data and not data.endswith(b"\n"):
        cut = data.rfind(b"\n")
        path.write_bytes(data[: cut + 1] if cut >= 0 else b"")


def one_thread_per_worker() -> None:
    """Limit BLAS/OpenMP thread pools to one thread in this process (numpy may be loaded)."""
    for var in ("OMP_NUM_THREADS", "OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ.setdefault(var, "1")
    try:
        from threadpoolctl import threadpool_limits
    except ImportError:  # pragma: no cover - scikit-learn depends on it
        return
    threadpool_limits(1)


def process_pool(n: int) -> cf.ProcessPoolExecutor:
    """A pool of ``n`` worker processes (forked on Linux), each with one BLAS thread."""
    ctx = mp.get_context("fork" if sys.platform.startswith("linux") else "spawn")
    return cf.ProcessPoolExecutor(max_workers=n, mp_context=ctx, initializer=one_thread_per_worker)


def _call(fn: TrialFn, spec: dict[str, Any]) -> dict[str, Any]:
    t0 = time.perf_counter()
    try:
        out = dict(fn(spec))
    except Exception as exc:  # recorded, not raised: one bad trial must not lose the others
        out = {"error": f"{type(exc).__name__}: {exc}", "traceback": traceback.format_exc(limit=5)}
    out["id"] = spec["id"]
    out["wall_s"] = time.perf_counter() - t0
    return out


class _Progress:
    """A one-line progress display on a terminal (quiet otherwise), redrawn when a trial
    finishes and, while the pool runs, once a second in between (the elapsed time keeps moving
    during long trials; from the main thread: no thread beside a forking pool)."""

    def __init__(self, total: int, done: int, label: str) -> None:
        self.total, self.done, self.label = total, done, label
        self.tty = sys.stderr.isatty()
        self.t0 = time.perf_counter()
        self.start = done
        self._show()

    def tick(self) -> None:
        """Redraw (the elapsed time) without a finished trial."""
        self._show()

    def _show(self) -> None:
        if not self.tty:
            return
        self._draw()

    def _draw(self) -> None:
        el = time.perf_counter() - self.t0
        n = self.done - self.start
        # no estimate before a trial of this call has finished (resumed trials cost nothing)
        eta = f"{(self.total - self.done) * el / n:6.0f}s" if n else "     ?"
        resumed = f" ({self.start} resumed)" if self.start else ""
        sys.stderr.write(
            f"\r{self.label}: {self.done}/{self.total}{resumed}  {el:6.0f}s elapsed  eta {eta} "
        )
        sys.stderr.flush()

    def step(self) -> None:
        self.done += 1
        self._show()

    def close(self) -> None:
        if self.tty:
            sys.stderr.write("\n")


def run_trials(
    fn: TrialFn,
    specs: Iterable[dict[str, Any]],
    out_dir: str | Path,
    *,
    processes: int | None = None,
    label: str = "trials",
    settings: dict[str, Any] | None = None,
    force_new: bool = False,
    scheduler: str | None = None,
) -> list[dict[str, Any]]:
    """Run every trial not yet in ``out_dir/results.jsonl``; return all results in spec order.

    Args:
        fn: module-level trial function ``spec -> result``.
        specs: trial specs, each with a unique ``"id"``.
        out_dir: output folder (created).
        processes: worker processes; ``None`` = all cores, 1 = in this process.
        label: progress label.
        settings: what the trials' results depend on besides their ids (the protocol's settings);
            stored in ``settings.json`` and compared on resume (:func:`check_settings`).
        force_new: start over in a folder made with other settings (the old files kept aside).
        scheduler: run on a Dask cluster: ``"local"`` (a loopback ``LocalCluster`` with
            ``processes`` workers) or a scheduler address ``"tcp://host:port"``; ``None``: the
            local process pool.
    """
    specs = list(specs)
    ids = [str(s.get("id", "")) for s in specs]
    if any(not i for i in ids):
        raise ConfigError("specs: every trial spec needs a non-empty 'id'")
    if len(set(ids)) != len(ids):
        dup = sorted({i for i in ids if ids.count(i) > 1})
        raise ConfigError(f"specs: trial ids must be unique, repeated: {dup[:5]}")
    if processes is not None and (isinstance(processes, bool) or processes < 1):
        raise ConfigError(f"processes: expected an int >= 1, got {processes!r}")
    out = Path(out_dir)
    if settings is not None:
        check_settings(out, settings, force_new=force_new)
    elif out.exists() and not out.is_dir():
        raise ConfigError(f"out: expected a folder, got the file {str(out)!r}")
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise ConfigError(f"out: cannot create the folder {str(out)!r}: {exc}") from None
    path = out / RESULTS
    done = load_results(out)  # refuses a damaged file before anything is rewritten
    _repair(path)
    todo = [s for s in specs if str(s["id"]) not in done]
    n_proc = processes if processes is not None else (os.cpu_count() or 1)
    prog = _Progress(len(specs), len(specs) - len(todo), label)
    with path.open("a", encoding="utf-8") as fh:

        def write(rec: dict[str, Any]) -> None:
            line = encode_record(rec)
            fh.write(line + "\n")
            fh.flush()
            os.fsync(fh.fileno())
            done[str(rec["id"])] = decode_record(line)  # as a resume will read it back
            prog.step()

        if scheduler is not None:
            if todo:
                _run_dask(fn, todo, scheduler, n_proc, write)
        elif n_proc <= 1 or len(todo) <= 1:
            for s in todo:
                write(_call(fn, s))
        else:
            with process_pool(n_proc) as pool:
                futs = [pool.submit(_call, fn, s) for s in todo]
                pending = set(futs)
                try:
                    while pending:
                        finished, pending = cf.wait(
                            pending, timeout=1.0, return_when=cf.FIRST_COMPLETED
                        )
                        for fut in finished:
                            write(fut.result())
                        if not finished:
                            prog.tick()
                except KeyboardInterrupt:
                    for f in futs:
                        f.cancel()
                    raise
    prog.close()
    return [done[i] for i in ids]


def check_scheduler(name: str, value: str | None) -> str | None:
    """A ``--scheduler`` value: None, ``"local"`` or ``tcp://host:port`` (else ConfigError)."""
    if value is None or value == "local":
        return value
    if not isinstance(value, str) or not value.startswith(("tcp://", "tls://")):
        raise ConfigError(
            f"{name}: expected 'local' or a scheduler address like tcp://host:8786, got {value!r}"
        )
    return value


def add_scheduler_argument(parser: Any) -> None:
    """The ``--scheduler`` flag of the parallel experiments."""
    parser.add_argument(
        "--scheduler",
        default=None,
        help="run the trials on a Dask cluster: 'local' (a LocalCluster on 127.0.0.1 with "
        "--processes workers) or a scheduler address tcp://host:8786 (default: the local "
        "process pool; needs the [cluster] extra)",
    )


def _run_dask(
    fn: TrialFn,
    todo: list[dict[str, Any]],
    scheduler: str,
    n_proc: int,
    write: Callable[[dict[str, Any]], None],
) -> None:
    """Run the trials on a Dask cluster, writing each result as it arrives."""
    check_scheduler("scheduler", scheduler)
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError:
        raise ConfigError(
            "scheduler: Dask's distributed is not installed (pip install 'multipih[cluster]')"
        ) from None
    import logging

    logging.getLogger("distributed").setLevel(logging.WARNING)  # no INFO chatter in the CLI
    cluster = None
    if scheduler == "local":
        cluster = LocalCluster(
            n_workers=n_proc,
            threads_per_worker=1,
            processes=True,
            host="127.0.0.1",
            dashboard_address=None,
            silence_logs=logging.WARNING,
        )
        client = Client(cluster)
    else:
        try:
            client = Client(scheduler, timeout=10)
        except (OSError, TimeoutError) as exc:
            raise ConfigError(f"scheduler: cannot reach {scheduler!r}: {exc}") from None
    try:
        client.run(one_thread_per_worker)
        futs = {
            client.submit(_call, fn, s, key=f"trial-{s['id']}-{os.getpid()}", pure=False): s
            for s in todo
        }
        try:
            for fut in as_completed(list(futs)):
                spec = futs[fut]
                try:
                    rec = fut.result()
                except Exception as exc:  # a worker died under the trial (KilledWorker, …)
                    rec = {
                        "id": spec["id"],
                        "error": f"worker lost: {type(exc).__name__}: {exc}",
                        "error_kind": "worker",
                    }
                write(rec)
        except KeyboardInterrupt:
            for f in futs:
                f.cancel()
            raise
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def _json_default(o: Any) -> Any:
    import numpy as np

    if isinstance(o, np.generic):
        return o.item()
    if isinstance(o, np.ndarray):
        return o.tolist()
    raise TypeError(f"not JSON serialisable: {type(o).__name__}")
