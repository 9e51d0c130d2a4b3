"""The Dask sweep of python/examples/sweep.py: a LocalCluster of two worker processes gives
the results of a serial loop."""

import importlib.util
import sys

import pytest

import flexlink
from conftest import ROOT


EXAMPLE = ROOT / "python" / "examples" / "sweep.py"


def load_example():
    spec = importlib.util.spec_from_file_location("sweep", EXAMPLE)
    module = importlib.util.module_from_spec(spec)
    sys.modules["sweep"] = module
    spec.loader.exec_module(module)
    return module


def test_a_dask_sweep_equals_a_serial_loop():
    distributed = pytest.importorskip("dask.distributed")
    sweep = load_example()
    model = flexlink.load(sweep.MODEL)
    sets = sweep.parameter_sets(1000)
    t_end = 0.5
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            # The workers import the example's functions by name, as a user's own module.
            client.upload_file(str(EXAMPLE))
            parallel = sweep.on_cluster(client, model, sets, t_end)
    assert parallel == sweep.serial(model, sets, t_end)
    assert len({r for r in parallel}) == len(sets)
