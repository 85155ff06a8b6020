"""The Dask study of python/examples/dlc_robustness.py, reduced to 120 runs on a
LocalCluster with 2 worker processes: the distributed result equals the same runs in
one batch in this process, and the probability and plot come out."""

import os
import pathlib
import sys

import numpy as np
import pytest

EXAMPLES = pathlib.Path(__file__).resolve().parents[1] / "examples"


@pytest.fixture()
def study_module(monkeypatch):
    # the workers import the example module by name, as they would a user's module
    monkeypatch.syspath_prepend(str(EXAMPLES))
    monkeypatch.setenv("PYTHONPATH", os.pathsep.join([str(EXAMPLES), *sys.path]))
    import dlc_robustness

    return dlc_robustness


def test_dask_study_on_two_workers(tmp_path, study_module):
    distributed = pytest.importorskip("dask.distributed")
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        result = study_module.study(client, runs=120, chunk=30, seed=3)
    params = study_module.sample_parameters(120, seed=3)
    local = study_module.run_chunk(params)
    assert np.array_equal(result["peak_roll_deg"], local["peak_roll_deg"])
    assert np.array_equal(result["peak_lateral_g"], local["peak_lateral_g"])
    assert 0.0 < result["probability"] < 1.0
    assert result["probability"] >= max(result["probability_roll"], result["probability_lateral"])
    factor = result["roll_stiffness_factor"]
    assert factor.min() >= 0.8 and factor.max() <= 1.2
    # the sampled ranges: ±20 % of the published values
    assert np.all(np.abs(result["ms"] / 2086.5 - 1) <= 0.2)
    path = tmp_path / "study.png"
    study_module.plot(result, str(path))
    assert path.stat().st_size > 10_000
