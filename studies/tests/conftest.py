"""Fixtures: the FMUs under test and a two-worker Dask cluster shared by the module's tests.

The FMUs come from $RAILDRIVE_FMU and $RAILVEHICLE_FMU, else the build's output (one
`cargo run --release -p fmu-build` writes both). A missing FMU fails the tests loudly
instead of skipping them: a green run that tested nothing would hide a broken build.
"""

from __future__ import annotations

import logging

import pytest

from studies.executor import QUIET_SCHEDULER
from studies.model import Model
from studies.profiles import RAILDRIVE, RAILVEHICLE, Profile


def _load(profile: Profile) -> Model:
    path = profile.default_path()
    if not path.is_file():
        pytest.fail(f"{profile.name} FMU not found at {path}: {profile.build_hint}, or set {profile.env_var}",
                    pytrace=False)
    return Model.load(path, profile)


@pytest.fixture(scope="session")
def model() -> Model:
    """The RailDrive FMU."""
    return _load(RAILDRIVE)


@pytest.fixture(scope="session")
def vehicle() -> Model:
    """The RailVehicle FMU."""
    return _load(RAILVEHICLE)


@pytest.fixture(scope="session")
def cluster():
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2,
        threads_per_worker=1,
        processes=True,
        dashboard_address=None,
        scheduler_kwargs=QUIET_SCHEDULER,
        silence_logs=logging.ERROR,
    ) as cluster:
        yield cluster

