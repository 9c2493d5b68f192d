"""Seed 004's published results, transcribed: its Tables 2, 4, 5 and 6 (success rate and assembly
time mean ± std of the successes, 100 trials per cell, on the real UR5e cell).

One table per component type (seed 004, Fig. 6; every part has four leads): type 1a — Table 2
(the paper's main table), 1b — Table 4, 2 — Table 5, 3 — Table 6 (Appendix B). Columns are its
seven scenarios (:data:`multipih.scenario.SEED004_SCENARIOS`, in that order); a time of ``None``
is the paper's "—" (no success). Transcribed as printed, including two oddities of the paper:
Table 4's times of SAC-CV, SAC-MV, SAC-EV and SAC-Force equal Table 2's digit for digit, and
Table 4 gives SAC-Force times beside success rates of 0 %.

Method names: the paper's RL methods as it names them; its conventional baselines under
multipih's method names (straight_down, random, spiral:
:mod:`multipih.control.baseline`).
"""

from __future__ import annotations

from dataclasses import dataclass

from multipih.exceptions import ConfigError
from multipih.scenario import SEED004_SCENARIOS

#: seed 004's table of each component type
COMPONENT_TABLES: dict[str, str] = {
    "1a": "Table 2",
    "1b": "Table 4",
    "2": "Table 5",
    "3": "Table 6",
}
#: the paper's methods, in its row order
PAPER_METHODS = (
    "SAC-SV",
    "SAC-CV",
    "SAC-MV",
    "SAC-EV",
    "SAC-Force",
    "straight_down",
    "random",
    "spiral",
)

_T = tuple[float, float] | None
# (table number, method): (success rate [%] per scenario, (mean [s], std [s]) per scenario)
_RAW: dict[tuple[str, str], tuple[tuple[int, ...], tuple[_T, ...]]] = {
    # Table 2
    ("2", "SAC-SV"): (
        (100, 100, 70, 100, 100, 100, 62),
        (
            (1.9, 0.19),
            (1.79, 0.22),
            (3.45, 1.44),
            (1.95, 0.21),
            (2.52, 0.78),
            (2.07, 0.32),
            (4.16, 1.49),
        ),
    ),
    ("2", "SAC-CV"): (
        (100, 100, 60, 100, 98, 100, 53),
        (
            (1.82, 0.19),
            (1.87, 0.19),
            (3.19, 1.37),
            (1.85, 0.18),
            (2.27, 0.85),
            (1.92, 0.25),
            (3.79, 1.29),
        ),
    ),
    ("2", "SAC-MV"): (
        (100, 98, 66, 94, 87, 97, 53),
        (
            (2.03, 0.48),
            (2.12, 0.63),
            (3.37, 1.34),
            (2.22, 0.91),
            (2.91, 1.23),
            (2.22, 0.71),
            (3.95, 1.46),
        ),
    ),
    ("2", "SAC-EV"): (
        (100, 94, 48, 100, 85, 93, 56),
        (
            (2.07, 0.28),
            (2.2, 0.62),
            (3.05, 1.05),
            (2.18, 0.25),
            (2.97, 1.14),
            (2.57, 0.88),
            (4.16, 1.09),
        ),
    ),
    ("2", "SAC-Force"): (
        (60, 10, 2, 38, 18, 2, 0),
        ((3.27, 1.51), (4.62, 0.81), (5.44, 1.3), (3.88, 1.52), (4.53, 1.11), (4.85, 0.48), None),
    ),
    ("2", "straight_down"): (
        (69, 0, 0, 42, 8, 0, 0),
        ((2.44, 0.96), None, None, (2.46, 0.82), (2.62, 0.89), None, None),
    ),
    ("2", "random"): (
        (81, 23, 4, 46, 28, 13, 0),
        ((2.35, 0.74), (3.11, 0.92), (3.16, 1.04), (2.63, 0.78), (2.59, 0.62), (2.92, 0.8), None),
    ),
    ("2", "spiral"): (
        (77, 26, 4, 52, 19, 6, 0),
        ((2.89, 0.94), (3.21, 1.1), (2.09, 0.18), (2.55, 0.7), (2.63, 0.79), (2.38, 0.62), None),
    ),
    # Table 4
    ("4", "SAC-SV"): (
        (100, 100, 59, 100, 95, 100, 45),
        (
            (1.9, 0.19),
            (1.86, 0.2),
            (3.53, 1.6),
            (1.89, 0.19),
            (2.45, 1.02),
            (1.93, 0.23),
            (4.23, 1.6),
        ),
    ),
    ("4", "SAC-CV"): (
        (100, 100, 57, 100, 93, 100, 44),
        (
            (1.82, 0.19),
            (1.87, 0.19),
            (3.19, 1.37),
            (1.85, 0.18),
            (2.27, 0.85),
            (1.92, 0.25),
            (3.79, 1.29),
        ),
    ),
    ("4", "SAC-MV"): (
        (100, 100, 48, 100, 95, 99, 39),
        (
            (2.03, 0.48),
            (2.12, 0.63),
            (3.37, 1.34),
            (2.22, 0.91),
            (2.91, 1.23),
            (2.22, 0.71),
            (3.95, 1.46),
        ),
    ),
    ("4", "SAC-EV"): (
        (94, 86, 68, 93, 77, 92, 48),
        (
            (2.07, 0.28),
            (2.2, 0.62),
            (3.05, 1.05),
            (2.18, 0.25),
            (2.97, 1.14),
            (2.57, 0.88),
            (4.16, 1.09),
        ),
    ),
    ("4", "SAC-Force"): (
        (0, 0, 0, 0, 0, 0, 0),
        ((3.27, 1.51), (4.62, 0.81), (5.44, 1.3), (3.88, 1.52), (4.53, 1.11), (4.85, 0.48), None),
    ),
    ("4", "straight_down"): (
        (86, 0, 0, 67, 26, 0, 0),
        ((1.77, 0.48), None, None, (2.18, 0.86), (1.93, 0.69), None, None),
    ),
    ("4", "random"): (
        (90, 26, 3, 75, 22, 14, 0),
        ((1.84, 0.33), (2.73, 0.9), (3.29, 1.16), (2.33, 0.87), (2.05, 0.66), (3.04, 0.81), None),
    ),
    ("4", "spiral"): (
        (98, 25, 1, 68, 26, 17, 0),
        ((1.99, 0.67), (2.81, 1.21), (3.71, 0.0), (2.29, 0.94), (2.46, 1.07), (2.76, 1.17), None),
    ),
    # Table 5
    ("5", "SAC-SV"): (
        (100, 100, 53, 100, 99, 100, 58),
        (
            (2.22, 0.23),
            (2.22, 0.26),
            (3.55, 1.5),
            (2.31, 0.32),
            (2.55, 0.69),
            (2.31, 0.32),
            (3.55, 1.44),
        ),
    ),
    ("5", "SAC-CV"): (
        (97, 97, 50, 95, 91, 94, 43),
        (
            (2.44, 0.73),
            (2.29, 0.65),
            (3.5, 1.38),
            (2.52, 0.73),
            (2.84, 1.01),
            (2.54, 0.79),
            (3.58, 1.32),
        ),
    ),
    ("5", "SAC-MV"): (
        (97, 95, 58, 99, 99, 97, 51),
        (
            (2.32, 0.68),
            (2.43, 0.76),
            (3.33, 1.34),
            (2.39, 0.61),
            (2.6, 0.8),
            (2.48, 0.75),
            (3.63, 1.3),
        ),
    ),
    ("5", "SAC-EV"): (
        (100, 100, 91, 100, 99, 100, 78),
        (
            (2.02, 0.2),
            (2.01, 0.21),
            (2.93, 1.11),
            (2.05, 0.25),
            (2.35, 0.58),
            (2.03, 0.29),
            (3.31, 1.23),
        ),
    ),
    ("5", "SAC-Force"): ((0, 0, 0, 0, 0, 0, 0), (None, None, None, None, None, None, None)),
    ("5", "straight_down"): (
        (79, 0, 0, 63, 28, 0, 0),
        ((2.46, 0.77), None, None, (2.82, 0.83), (2.71, 0.71), None, None),
    ),
    ("5", "random"): (
        (92, 18, 2, 67, 41, 13, 0),
        ((2.41, 0.63), (3.16, 0.92), (4.12, 0.3), (2.81, 0.89), (2.82, 0.66), (3.0, 0.88), None),
    ),
    ("5", "spiral"): (
        (90, 21, 0, 56, 26, 18, 0),
        ((3.08, 1.04), (3.68, 0.91), None, (3.19, 0.97), (3.14, 1.08), (3.62, 0.76), None),
    ),
    # Table 6
    ("6", "SAC-SV"): (
        (100, 100, 67, 100, 100, 100, 61),
        (
            (1.9, 0.17),
            (1.91, 0.21),
            (3.22, 1.54),
            (1.87, 0.22),
            (2.08, 0.43),
            (1.89, 0.2),
            (3.5, 1.54),
        ),
    ),
    ("6", "SAC-CV"): (
        (100, 100, 52, 100, 100, 100, 46),
        (
            (1.82, 0.15),
            (1.88, 0.22),
            (2.9, 1.51),
            (1.81, 0.17),
            (2.0, 0.39),
            (1.89, 0.22),
            (3.42, 1.59),
        ),
    ),
    ("6", "SAC-MV"): (
        (100, 100, 64, 100, 97, 100, 54),
        (
            (1.83, 0.18),
            (1.92, 0.22),
            (3.14, 1.5),
            (1.93, 0.25),
            (2.28, 0.88),
            (1.93, 0.25),
            (3.45, 1.55),
        ),
    ),
    ("6", "SAC-EV"): (
        (100, 100, 83, 100, 100, 100, 75),
        (
            (1.83, 0.19),
            (1.82, 0.2),
            (2.48, 1.11),
            (1.82, 0.22),
            (1.97, 0.4),
            (1.84, 0.21),
            (2.88, 1.38),
        ),
    ),
    ("6", "SAC-Force"): ((0, 0, 0, 0, 0, 0, 0), (None, None, None, None, None, None, None)),
    ("6", "straight_down"): (
        (8, 0, 0, 9, 12, 0, 0),
        ((3.2, 0.84), None, None, (2.72, 1.07), (2.02, 0.63), None, None),
    ),
    ("6", "random"): (
        (12, 3, 3, 24, 17, 12, 0),
        ((2.71, 0.8), (2.28, 0.35), (3.59, 0.44), (2.05, 0.5), (2.47, 0.86), (2.1, 0.6), None),
    ),
    ("6", "spiral"): (
        (16, 3, 0, 22, 20, 7, 0),
        ((2.92, 0.94), (3.34, 0.67), None, (2.65, 0.94), (2.42, 0.98), (4.41, 0.45), None),
    ),
}
_TABLE_OF = {"2": "1a", "4": "1b", "5": "2", "6": "3"}


@dataclass(frozen=True)
class PaperCell:
    """One cell of seed 004's tables.

    Attributes:
        component: the component type ("1a", "1b", "2", "3").
        table: where it is printed ("Table 2", ...).
        method: the method (:data:`PAPER_METHODS`).
        scenario: the scenario's name (:data:`multipih.scenario.SEED004_SCENARIOS`).
        success_rate_pct: the success rate [%] (of 100 trials).
        time_mean_s, time_std_s: the assembly time of the successes [s]; None where the paper
            prints "—".
    """

    component: str
    table: str
    method: str
    scenario: str
    success_rate_pct: int
    time_mean_s: float | None
    time_std_s: float | None


def paper_cell(component: str, method: str, scenario: str) -> PaperCell:
    """One transcribed cell; a :class:`~multipih.exceptions.ConfigError` names a bad key."""
    if component not in COMPONENT_TABLES:
        raise ConfigError(f"component: expected one of {list(COMPONENT_TABLES)}, got {component!r}")
    if method not in PAPER_METHODS:
        raise ConfigError(f"method: expected one of {list(PAPER_METHODS)}, got {method!r}")
    if scenario not in SEED004_SCENARIOS:
        raise ConfigError(f"scenario: expected one of {list(SEED004_SCENARIOS)}, got {scenario!r}")
    table = COMPONENT_TABLES[component]
    sr, times = _RAW[(table.split()[1], method)]
    k = list(SEED004_SCENARIOS).index(scenario)
    t = times[k]
    return PaperCell(
        component=component,
        table=table,
        method=method,
        scenario=scenario,
        success_rate_pct=sr[k],
        time_mean_s=None if t is None else t[0],
        time_std_s=None if t is None else t[1],
    )


def paper_cells() -> list[PaperCell]:
    """Every transcribed cell: component type, then method, then scenario (the paper's order)."""
    return [
        paper_cell(c, m, s)
        for c in COMPONENT_TABLES
        for m in PAPER_METHODS
        for s in SEED004_SCENARIOS
    ]
