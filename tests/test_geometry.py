"""Peg-hole specs: TOML in/out, validation messages, derived geometry."""

from __future__ import annotations

import math
import tomllib

import numpy as np
import pytest

from multipih.exceptions import SpecError
from multipih.geometry import (
    PegHoleSet,
    builtin_set_names,
    convex_hull_indices,
    equivalent_plane,
    hull_pair,
    load_set,
)
from tests.conftest import small_set


def test_builtin_sets_are_the_papers_table_one_and_a_tht_part() -> None:
    assert builtin_set_names() == ["Q1", "Q2", "Q3", "THT4"]
    q1, q2, q3 = (load_set(n) for n in ("Q1", "Q2", "Q3"))
    assert (q1.n_pegs, q2.n_pegs, q3.n_pegs) == (7, 6, 7)
    assert (q1.peg_diameter_mm, q1.hole_diameter_mm, q1.peg_length_mm) == (13.95, 14.01, 40.0)
    assert (q2.peg_diameter_mm, q2.hole_diameter_mm, q2.peg_length_mm) == (11.96, 12.18, 25.0)
    assert (q3.peg_diameter_mm, q3.hole_diameter_mm, q3.peg_length_mm) == (9.95, 10.01, 40.0)
    assert q1.radial_clearance_mm == pytest.approx(0.03)
    assert q2.radial_clearance_mm == pytest.approx(0.11)
    assert math.degrees(q1.jamming_angle_rad) == pytest.approx(5.3046, abs=1e-3)


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
def test_layouts_are_non_uniform(name: str) -> None:
    xy = np.asarray(load_set(name).layout_mm)
    d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
    nearest = np.sort(d, axis=1)[:, 1]
    assert nearest.max() - nearest.min() > 0.5  # not a regular pattern


def test_toml_round_trip_gives_an_equal_spec(tmp_path) -> None:
    spec = small_set(hull_pair=(0, 1), description='with "quotes"')
    path = tmp_path / "s.toml"
    spec.save(path)
    assert PegHoleSet.load(path) == spec
    assert PegHoleSet.from_dict(tomllib.loads(spec.to_toml())) == spec


@pytest.mark.parametrize(
    ("changes", "match"),
    [
        (
            {"peg_diameter_mm": 10.01},
            r"peg_diameter_mm: expected a value < hole_diameter_mm = 10.01.*got 10.01",
        ),
        ({"peg_diameter_mm": 12.0}, r"peg_diameter_mm: expected a value < hole_diameter_mm"),
        ({"peg_length_mm": 0.0}, r"peg_length_mm: expected a value > 0, got 0.0"),
        (
            {"peg_plate_thickness_mm": -1.0},
            r"peg_plate_thickness_mm: expected a value > 0, got -1.0",
        ),
        ({"friction": 0.0}, r"friction: expected a value in \(0, 2\), got 0.0"),
        ({"friction": 2.5}, r"friction: expected a value in \(0, 2\), got 2.5"),
        ({"friction": float("nan")}, r"friction: expected a finite number, got nan"),
        ({"hole_diameter_mm": float("nan")}, r"hole_diameter_mm: expected a finite number"),
        ({"layout_mm": ((0.0, 0.0),)}, r"layout_mm: expected at least 2 pegs, got 1"),
        (
            {"layout_mm": ((0.0, 0.0), (8.0, 0.0))},
            r"layout_mm: holes 0 and 1 overlap.*got 8.000 mm",
        ),
        ({"layout_mm": ((0.0, 0.0), (36.0, 0.0))}, r"layout_mm\[1\]: hole off the hole plate"),
        (
            {"layout_mm": ((0.0, 0.0), (1.0, float("nan")))},
            r"layout_mm\[1\]\[1\]: expected a finite number",
        ),
        (
            {"hole_depth_mm": 10.0},
            r"hole_depth_mm: expected a value >= peg_length_mm = 15.0, got 10.0",
        ),
        ({"chamfer_mm": -0.1}, r"chamfer_mm: expected a value >= 0"),
        ({"hull_pair": (0, 5)}, r"hull_pair: expected indices in \[0, 2\]"),
        ({"name": ""}, r"name: expected a non-empty string"),
    ],
)
def test_bad_specs_are_refused_with_the_field_range_and_value(changes: dict, match: str) -> None:
    with pytest.raises(SpecError, match=match):
        small_set(**changes)


def test_unknown_key_in_toml_is_refused(tmp_path) -> None:
    text = small_set().to_toml() + "peg_lenght_mm = 40.0\n"
    path = tmp_path / "typo.toml"
    path.write_text(text)
    with pytest.raises(SpecError, match=r"unknown key\(s\) \['peg_lenght_mm'\]; valid keys"):
        PegHoleSet.load(path)


def test_missing_key_and_bad_toml_are_refused(tmp_path) -> None:
    data = tomllib.loads(small_set().to_toml())
    del data["friction"]
    with pytest.raises(SpecError, match=r"missing required key\(s\) \['friction'\]"):
        PegHoleSet.from_dict(data)
    bad = tmp_path / "bad.toml"
    bad.write_text("name = [unclosed\n")
    with pytest.raises(SpecError, match="not valid TOML"):
        PegHoleSet.load(bad)
    with pytest.raises(SpecError, match="expected one of"):
        load_set("Q9")


def test_hull_pair_must_be_a_hull_edge() -> None:
    spec = small_set(layout_mm=((0.0, 0.0), (24.0, 0.0), (12.0, 20.0), (12.0, 7.0)))
    assert sorted(convex_hull_indices(np.asarray(spec.layout_mm))) == [0, 1, 2]
    with pytest.raises(SpecError, match="adjacent vertices of the layout's convex hull"):
        spec.replace(hull_pair=(0, 3))


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
def test_every_other_peg_lies_inside_the_hull_edge(name: str) -> None:
    spec = load_set(name)
    ep = equivalent_plane(spec)
    i, j = ep.pair
    assert {i, j} == set(hull_pair(spec))
    pts = ep.layout_p_m(spec)
    assert pts[i, 0] == pytest.approx(0.0, abs=1e-12) and pts[j, 0] == pytest.approx(0.0, abs=1e-12)
    assert pts[i, 1] == pytest.approx(-ep.half_spacing_m) and pts[j, 1] == pytest.approx(
        ep.half_spacing_m
    )
    others = [k for k in range(spec.n_pegs) if k not in (i, j)]
    assert np.all(pts[others, 0] < -1e-3)  # strictly inward of the edge: they tilt away
    assert ep.inner_depth_m == pytest.approx(-pts[others, 0].max())
    R = ep.R_b_p
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
    assert np.linalg.det(R) == pytest.approx(1.0)


def test_tht4_is_a_four_lead_part_through_a_board() -> None:
    tht = load_set("THT4")
    assert tht.n_pegs == 4 and tht.through_holes
    assert 0.6 <= tht.peg_diameter_mm <= 1.0
    assert 0.1 <= tht.radial_clearance_mm <= 0.2
    assert tht.hole_depth_mm == 1.6 < tht.peg_length_mm  # leads longer than the board is thick
    xy = np.asarray(tht.layout_mm)
    d = np.linalg.norm(xy[:, None] - xy[None], axis=-1)
    nearest = np.sort(d, axis=1)[:, 1]
    assert nearest.max() - nearest.min() > 0.5  # not a regular pattern


def test_through_holes_let_the_pegs_be_longer_than_the_holes_are_deep(tmp_path) -> None:
    with pytest.raises(SpecError, match=r"hole_depth_mm: expected a value >= peg_length_mm"):
        small_set(hole_depth_mm=2.0)
    board = small_set(hole_depth_mm=2.0, through_holes=True)
    path = tmp_path / "board.toml"
    board.save(path)
    assert PegHoleSet.load(path) == board  # written and read back with the flag
    assert "through_holes" not in small_set().to_toml()  # blind: the default, not written
    with pytest.raises(SpecError, match=r"through_holes: expected true or false, got 1"):
        small_set(through_holes=1)


def _first_contact_depths_m(spec, tilt_rad: float, n: int = 3001):
    """Brute force in the tilt plane: for the lowest tip point at each position x0 across the
    hole, how far the tilted peg drops below the top face before it touches (its outline
    against the hole's, sampled densely), and where its high tip edge is then (x, z)."""
    a = abs(tilt_rad)
    r, R, c = spec.peg_radius_m, spec.hole_radius_m, spec.chamfer_mm / 1000.0
    w = 2.0 * r * math.cos(a)
    x0 = np.linspace(-(R + c) - 1e-3, R + c + w + 1e-3, n)
    # the hole's upper outline: top face, chamfer, bore wall (deep)
    xs = np.linspace(-(R + c) - 3e-3, R + c + 3e-3, 6001)
    ax = np.abs(xs)
    us = np.where(ax >= R + c, 0.0, np.where(ax >= R, -(R + c - ax), -1.0))
    # wall edges sampled too (vertical faces: the highest point of each)
    xs = np.concatenate([xs, [-R, R]])
    us = np.concatenate([us, [-c, -c]])
    drops = np.empty(n)
    for k, x in enumerate(x0):
        dx = xs - x
        on_face = (dx >= -w) & (dx <= 0.0)
        peg = np.where(on_face, -dx * math.tan(a), np.where(dx > 0.0, dx / math.tan(a), np.inf))
        drops[k] = (peg - us).min()
    return x0, drops, w, 2.0 * r * math.sin(a)


@pytest.mark.parametrize("name", ["Q1", "Q2", "Q3"])
@pytest.mark.parametrize("chamfer_mm", [0.0, 0.5])
def test_the_tip_dip_bounds_every_first_contact_of_a_peg_too_tilted_for_its_bore(name, chamfer_mm):
    from dataclasses import replace

    from multipih.geometry.derived import tip_entry_dip_m

    spec = replace(load_set(name), chamfer_mm=chamfer_mm)
    r, R = spec.peg_radius_m, spec.hole_radius_m
    n_wide = 0
    for deg in (1.0, 3.0, 5.5, 6.5, 8.0, 10.0):
        a = math.radians(deg)
        dip = tip_entry_dip_m(spec, a)
        assert dip == pytest.approx(tip_entry_dip_m(spec, -a))
        _, drops, _, _ = _first_contact_depths_m(spec, a)
        if r >= R * math.cos(a):
            # wider across the tilt plane than the bore: wherever it comes down, it touches
            # within the dip — and the bound is nearly reached (not a loose margin)
            n_wide += 1
            assert drops.max() <= dip + 1e-9, (name, chamfer_mm, deg)
            assert drops.max() >= 0.85 * dip, (name, chamfer_mm, deg)
        else:
            # it fits: placed over its bore it passes the dip untouched (into the hole)
            assert drops.max() > dip, (name, chamfer_mm, deg)
    assert n_wide >= (0 if name == "Q2" else 2)  # Q2's 0.11 mm fits its bore up to 10.9°


def test_tip_dip_refuses_a_tilt_that_is_not_one():
    from multipih.geometry.derived import tip_entry_dip_m

    with pytest.raises(SpecError, match="tilt_rad"):
        tip_entry_dip_m(load_set("Q1"), float("nan"))
    with pytest.raises(SpecError, match="tilt_rad"):
        tip_entry_dip_m(load_set("Q1"), 2.0)
