"""Shared fixtures: small generated sets and simulators, built once per session."""

from __future__ import annotations

import pytest

from multipih.experiment.runner import one_thread_per_worker
from multipih.geometry import PegHoleSet, load_set
from multipih.model import SceneConfig
from multipih.sim import SensorConfig, Sim, SimConfig

# one BLAS/OpenMP thread, as every experiment worker: on a loaded 2-core machine BLAS threads
# made one GMM fit ten times slower
one_thread_per_worker()


def small_set(**changes: object) -> PegHoleSet:
    """A 3-peg set with 0.03 mm clearance and short pegs: fast to simulate."""
    base = PegHoleSet(
        name="tiny3",
        peg_diameter_mm=9.95,
        hole_diameter_mm=10.01,
        peg_length_mm=15.0,
        hole_depth_mm=18.0,
        layout_mm=((0.0, 0.0), (22.0, 0.0), (9.0, 19.0)),
        peg_plate_radius_mm=30.0,
        peg_plate_thickness_mm=6.0,
        hole_plate_radius_mm=40.0,
        friction=0.4,
        density_kg_m3=2700.0,
    )
    return base.replace(**changes) if changes else base


@pytest.fixture(scope="session", autouse=True)
def _fit_cache_in_a_temporary_folder(tmp_path_factory: pytest.TempPathFactory) -> None:
    """The tests' GMM fits are cached in a folder of their own, not the user's cache."""
    import os

    os.environ["MULTIPIH_CACHE_DIR"] = str(tmp_path_factory.mktemp("multipih-cache"))


@pytest.fixture(scope="session")
def tiny_set() -> PegHoleSet:
    return small_set()


@pytest.fixture(scope="session")
def q1() -> PegHoleSet:
    return load_set("Q1")


@pytest.fixture(scope="session")
def tiny_wrist_sim(tiny_set: PegHoleSet) -> Sim:
    return Sim(
        tiny_set,
        SceneConfig(drive="wrist", n_segments=16),
        SimConfig(time_limit_s=30.0),
        SensorConfig.ideal(),
    )


@pytest.fixture(scope="session")
def tiny_ur5e_sim(tiny_set: PegHoleSet) -> Sim:
    return Sim(
        tiny_set,
        SceneConfig(drive="ur5e", n_segments=16),
        SimConfig(time_limit_s=30.0),
        SensorConfig.ideal(),
    )
