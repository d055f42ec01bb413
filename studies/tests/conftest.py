"""Fixtures: the FMU under test and a two-worker Dask cluster shared by the module's tests.

The FMU comes from $RAILDRIVE_FMU, else the build's output. A missing FMU fails the tests
loudly instead of skipping them: a green run that tested nothing would hide a broken build.
"""

from __future__ import annotations

import logging

import pytest

from studies.executor import QUIET_SCHEDULER
from studies.model import BUILD_HINT, Model, default_fmu_path


@pytest.fixture(scope="session")
def model() -> Model:
    path = default_fmu_path()
    if not path.is_file():
        pytest.fail(f"RailDrive FMU not found at {path}: {BUILD_HINT}, or set RAILDRIVE_FMU", pytrace=False)
    return Model.load(path)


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

