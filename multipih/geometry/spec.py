"""The peg-hole set specification: a frozen, validated description of a multi-peg part.

A :class:`PegHoleSet` is data a user can write by hand in TOML (millimetres, ``_mm`` keys).
Pegs and holes share one layout: ``layout_mm`` holds the peg centres on the peg plate, and the
holes sit at the same places on the hole plate.
"""

from __future__ import annotations

import math
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path
from typing import Any

import numpy as np

from multipih.exceptions import SpecError

_MIN_WALL_MM = 1.0  # the least hole-plate material allowed between two holes or a hole and the edge


def _num(name: str, value: Any) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.floating, np.integer)):
        raise SpecError(f"{name}: expected a number, got {value!r}")
    v = float(value)
    if not math.isfinite(v):
        raise SpecError(f"{name}: expected a finite number, got {value!r}")
    return v


def _pos(name: str, value: Any) -> float:
    v = _num(name, value)
    if v <= 0.0:
        raise SpecError(f"{name}: expected a value > 0, got {value!r}")
    return v


@dataclass(frozen=True)
class PegHoleSet:
    """A multi-peg / multi-hole part pair.

    Attributes:
        name: short identifier, e.g. ``"Q1"``.
        peg_diameter_mm: peg diameter d [mm].
        hole_diameter_mm: hole diameter D [mm], D > d.
        peg_length_mm: peg length l [mm] (from the peg plate's bottom face to the tip).
        hole_depth_mm: hole depth [mm]; at least the peg length, so a full insertion seats the
            plates — unless ``through_holes``: then it is the board's thickness, and the pegs
            (leads) may be longer than it.
        layout_mm: peg centres on the peg plate, ``((x, y), ...)`` [mm]; holes use the same layout.
        peg_plate_radius_mm: radius of the peg plate disc [mm].
        peg_plate_thickness_mm: thickness of the peg plate disc [mm].
        hole_plate_radius_mm: radius of the hole plate [mm].
        friction: Coulomb friction coefficient μ between pegs and holes, in (0, 2).
        density_kg_m3: material density of the peg plate and pegs [kg/m³].
        chamfer_mm: 45° chamfer on the hole entry [mm]; 0 for none.
        material: free text.
        description: free text (where the values come from).
        hull_pair: optional explicit choice of the constrained-state pair (two peg indices that are
            adjacent vertices of the layout's convex hull); ``None`` picks one (see
            :func:`multipih.geometry.derived.hull_pair`).
        through_holes: the hole plate is a board with holes through it (a PCB): no hole
            bottom, the pegs pass through, and a full insertion (every peg at depth ≥ l) seats
            the peg plate (the component's body) on the board. The board is solid between the
            holes (:mod:`multipih.model.scene`). Default ``False``: blind holes.
    """

    name: str
    peg_diameter_mm: float
    hole_diameter_mm: float
    peg_length_mm: float
    hole_depth_mm: float
    layout_mm: tuple[tuple[float, float], ...]
    peg_plate_radius_mm: float
    peg_plate_thickness_mm: float
    hole_plate_radius_mm: float
    friction: float
    density_kg_m3: float
    chamfer_mm: float = 0.0
    material: str = ""
    description: str = ""
    hull_pair: tuple[int, int] | None = field(default=None)
    through_holes: bool = False

    def __post_init__(self) -> None:
        if not isinstance(self.name, str) or not self.name.strip():
            raise SpecError(f"name: expected a non-empty string, got {self.name!r}")
        for f in (
            "peg_diameter_mm",
            "hole_diameter_mm",
            "peg_length_mm",
            "hole_depth_mm",
            "peg_plate_radius_mm",
            "peg_plate_thickness_mm",
            "hole_plate_radius_mm",
            "density_kg_m3",
        ):
            object.__setattr__(self, f, _pos(f, getattr(self, f)))
        chamfer = _num("chamfer_mm", self.chamfer_mm)
        if chamfer < 0.0:
            raise SpecError(f"chamfer_mm: expected a value >= 0, got {self.chamfer_mm!r}")
        object.__setattr__(self, "chamfer_mm", chamfer)
        mu = _num("friction", self.friction)
        if not 0.0 < mu < 2.0:
            raise SpecError(f"friction: expected a value in (0, 2), got {self.friction!r}")
        object.__setattr__(self, "friction", mu)
        for f in ("material", "description"):
            if not isinstance(getattr(self, f), str):
                raise SpecError(f"{f}: expected a string, got {getattr(self, f)!r}")

        d, D = self.peg_diameter_mm, self.hole_diameter_mm
        if d >= D:
            raise SpecError(
                f"peg_diameter_mm: expected a value < hole_diameter_mm = {D} (a peg must fit its "
                f"hole), got {d}"
            )
        if not isinstance(self.through_holes, bool):
            raise SpecError(f"through_holes: expected true or false, got {self.through_holes!r}")
        if not self.through_holes and self.hole_depth_mm < self.peg_length_mm:
            raise SpecError(
                f"hole_depth_mm: expected a value >= peg_length_mm = {self.peg_length_mm}, "
                f"got {self.hole_depth_mm} (blind holes; through_holes = true makes it a board's "
                "thickness)"
            )
        if chamfer >= self.hole_depth_mm / 2:
            raise SpecError(
                f"chamfer_mm: expected a value < hole_depth_mm / 2 = {self.hole_depth_mm / 2}, "
                f"got {chamfer}"
            )
        object.__setattr__(self, "layout_mm", self._check_layout(self.layout_mm))
        if self.hull_pair is not None:
            object.__setattr__(self, "hull_pair", self._check_hull_pair(self.hull_pair))

    # -- validation of the layout ---------------------------------------------------------------

    def _check_layout(self, layout: Any) -> tuple[tuple[float, float], ...]:
        try:
            pts = [tuple(p) for p in layout]
        except TypeError:
            raise SpecError(f"layout_mm: expected a list of [x, y] pairs, got {layout!r}") from None
        out: list[tuple[float, float]] = []
        for i, p in enumerate(pts):
            if len(p) != 2:
                raise SpecError(f"layout_mm[{i}]: expected an [x, y] pair, got {list(p)!r}")
            out.append((_num(f"layout_mm[{i}][0]", p[0]), _num(f"layout_mm[{i}][1]", p[1])))
        if len(out) < 2:
            raise SpecError(f"layout_mm: expected at least 2 pegs, got {len(out)}")
        xy = np.asarray(out)
        D = self.hole_diameter_mm
        for i in range(len(out)):
            for j in range(i + 1, len(out)):
                dist = float(np.linalg.norm(xy[i] - xy[j]))
                need = D + _MIN_WALL_MM
                if dist < need:
                    raise SpecError(
                        f"layout_mm: holes {i} and {j} overlap or leave less than "
                        f"{_MIN_WALL_MM} mm "
                        f"of wall: centre distance expected >= {need:.3f} mm (D + wall), "
                        f"got {dist:.3f} mm"
                    )
        radii = np.linalg.norm(xy, axis=1)
        for i, rho in enumerate(radii):
            need = self.hole_plate_radius_mm - D / 2 - _MIN_WALL_MM
            if rho > need:
                raise SpecError(
                    f"layout_mm[{i}]: hole off the hole plate: centre radius expected <= "
                    f"{need:.3f} mm (hole_plate_radius_mm - D/2 - wall), got {rho:.3f} mm"
                )
            need_p = self.peg_plate_radius_mm - self.peg_diameter_mm / 2
            if rho > need_p:
                raise SpecError(
                    f"layout_mm[{i}]: peg off the peg plate: centre radius expected <= "
                    f"{need_p:.3f} mm (peg_plate_radius_mm - d/2), got {rho:.3f} mm"
                )
        return tuple(out)

    def _check_hull_pair(self, pair: Any) -> tuple[int, int]:
        from multipih.geometry.derived import convex_hull_indices

        try:
            i, j = (int(v) for v in pair)
        except (TypeError, ValueError):
            raise SpecError(f"hull_pair: expected two peg indices, got {pair!r}") from None
        n = len(self.layout_mm)
        for v in (i, j):
            if not 0 <= v < n:
                raise SpecError(f"hull_pair: expected indices in [0, {n - 1}], got {[i, j]}")
        hull = convex_hull_indices(np.asarray(self.layout_mm))
        edges = {frozenset((hull[k], hull[(k + 1) % len(hull)])) for k in range(len(hull))}
        if frozenset((i, j)) not in edges:
            raise SpecError(
                f"hull_pair: expected two adjacent vertices of the layout's convex hull "
                f"(hull order {hull}), got {[i, j]}"
            )
        return (i, j)

    # -- convenience in SI -------------------------------------------------------------------------

    @property
    def n_pegs(self) -> int:
        return len(self.layout_mm)

    @property
    def peg_radius_m(self) -> float:
        return self.peg_diameter_mm / 2000.0

    @property
    def hole_radius_m(self) -> float:
        return self.hole_diameter_mm / 2000.0

    @property
    def peg_length_m(self) -> float:
        return self.peg_length_mm / 1000.0

    @property
    def hole_depth_m(self) -> float:
        return self.hole_depth_mm / 1000.0

    @property
    def layout_m(self) -> np.ndarray:
        """Peg centres in the plate frame, shape (n, 2) [m]."""
        return np.asarray(self.layout_mm, dtype=float) / 1000.0

    @property
    def radial_clearance_mm(self) -> float:
        return (self.hole_diameter_mm - self.peg_diameter_mm) / 2.0

    @property
    def jamming_angle_rad(self) -> float:
        """arccos(d/D): above it a peg cannot enter its hole [rad]."""
        return math.acos(self.peg_diameter_mm / self.hole_diameter_mm)

    def replace(self, **changes: Any) -> PegHoleSet:
        """A copy with some fields changed (validated again)."""
        data = {f.name: getattr(self, f.name) for f in fields(self)}
        unknown = set(changes) - set(data)
        if unknown:
            raise SpecError(f"unknown field(s) {sorted(unknown)}; valid fields: {sorted(data)}")
        data.update(changes)
        return PegHoleSet(**data)

    # -- TOML in and out ---------------------------------------------------------------------

    @classmethod
    def from_dict(cls, data: dict[str, Any], *, source: str = "spec") -> PegHoleSet:
        """Build from a plain mapping (as read from TOML), refusing unknown and missing keys."""
        if not isinstance(data, dict):
            raise SpecError(f"{source}: expected a table of fields, got {type(data).__name__}")
        valid = {f.name: f for f in fields(cls)}
        unknown = sorted(set(data) - set(valid))
        if unknown:
            raise SpecError(f"{source}: unknown key(s) {unknown}; valid keys: {sorted(valid)}")
        required = [n for n, f in valid.items() if _is_required(f)]
        missing = [n for n in required if n not in data]
        if missing:
            raise SpecError(f"{source}: missing required key(s) {missing}")
        kwargs = dict(data)
        if "hull_pair" in kwargs and kwargs["hull_pair"] is not None:
            kwargs["hull_pair"] = tuple(kwargs["hull_pair"])
        try:
            return cls(**kwargs)
        except SpecError as exc:
            raise SpecError(f"{source}: {exc}") from None

    @classmethod
    def load(cls, path: str | Path) -> PegHoleSet:
        """Read a spec from a TOML file."""
        p = Path(path)
        if not p.is_file():
            raise SpecError(f"spec file: expected an existing TOML file, got {str(p)!r}")
        try:
            raw = p.read_bytes()
        except OSError as exc:
            raise SpecError(f"{p}: cannot read the spec file: {exc}") from None
        try:
            text = raw.decode("utf-8")
        except UnicodeDecodeError as exc:
            raise SpecError(
                f"{p}: expected a UTF-8 TOML text file, got undecodable bytes at offset "
                f"{exc.start} ({exc.reason})"
            ) from None
        try:
            data = tomllib.loads(text)
        except tomllib.TOMLDecodeError as exc:
            raise SpecError(f"{p}: not valid TOML: {exc}") from None
        return cls.from_dict(data, source=str(p))

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for f in fields(self):
            v = getattr(self, f.name)
            if f.name == "layout_mm":
                v = [list(p) for p in v]
            elif f.name == "hull_pair":
                if v is None:
                    continue
                v = list(v)
            elif f.name == "through_holes" and not v:
                continue  # the default: blind holes (older spec files have no such key)
            out[f.name] = v
        return out

    def to_toml(self) -> str:
        """TOML text that :meth:`load` reads back to an equal spec."""
        lines = []
        for k, v in self.to_dict().items():
            lines.append(f"{k} = {_toml_value(v)}")
        return "\n".join(lines) + "\n"

    def save(self, path: str | Path) -> None:
        Path(path).write_text(self.to_toml(), encoding="utf-8")


def _is_required(f: Any) -> bool:
    from dataclasses import MISSING

    return f.default is MISSING and f.default_factory is MISSING


def _toml_value(v: Any) -> str:
    if isinstance(v, str):
        return '"' + v.replace("\\", "\\\\").replace('"', '\\"') + '"'
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    raise SpecError(f"cannot write {v!r} to TOML")


_BUILTIN = Path(__file__).resolve().parent.parent / "data"


def builtin_set_names() -> list[str]:
    return sorted(p.stem for p in _BUILTIN.glob("*.toml"))


def load_set(name_or_path: str | Path) -> PegHoleSet:
    """A built-in set by name (``"Q1"``, ``"Q2"``, ``"Q3"``, ``"THT4"``) or a spec from a TOML
    path."""
    s = str(name_or_path)
    builtin = _BUILTIN / f"{s}.toml"
    if builtin.is_file():
        return PegHoleSet.load(builtin)
    p = Path(s)
    if p.suffix == ".toml" or p.exists():
        return PegHoleSet.load(p)
    raise SpecError(
        f"set: expected one of {builtin_set_names()} or a path to a .toml file, got {s!r}"
    )
