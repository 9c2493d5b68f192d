"""Write the committed model files: set specs and MJCF for Q1–Q3 with both drives.

``models/sets/<set>.toml`` are copies of the built-in specs (``multipih/data``), and
``models/mjcf/<set>_<drive>.xml`` the generated scenes. A test regenerates them and compares.
"""

from __future__ import annotations

from pathlib import Path

from multipih._validate import writable_dir
from multipih.exceptions import ConfigError
from multipih.geometry import builtin_set_names, load_set
from multipih.model.scene import DRIVES, SceneConfig, to_mjcf

_DATA = Path(__file__).resolve().parent.parent / "data"


def model_files() -> dict[str, str]:
    """Relative path -> file text of everything ``generate_models`` writes."""
    out: dict[str, str] = {}
    for name in builtin_set_names():
        out[f"sets/{name}.toml"] = (_DATA / f"{name}.toml").read_text(encoding="utf-8")
        peg_set = load_set(name)
        for drive in DRIVES:
            out[f"mjcf/{name}_{drive}.xml"] = to_mjcf(peg_set, SceneConfig(drive=drive))
    return out


def generate_models(out_dir: str | Path = "models") -> list[Path]:
    """Write :func:`model_files` under ``out_dir``; returns the paths written.

    Raises:
        ConfigError: ``out_dir`` (or a folder or file under it) cannot be created or written.
    """
    root = writable_dir("out_dir", out_dir)
    written = []
    for rel, text in model_files().items():
        p = root / rel
        try:
            p.parent.mkdir(parents=True, exist_ok=True)
            p.write_text(text, encoding="utf-8")
        except OSError as exc:
            raise ConfigError(
                f"out_dir: cannot write {str(p)!r} under {str(root)!r} ({exc.strerror or exc})"
            ) from None
        written.append(p)
    return written
