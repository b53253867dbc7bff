"""diagnose's candidate fits on a local Dask cluster: the answer this machine gives, every figure of it."""

import pytest

import steerid
from support import EXAMPLE
from steerid.errors import InputError
from steerid.models.params import Model


def _strip(doc):
    """diagnosis.yaml without what differs run to run (seconds, the command line)."""
    if isinstance(doc, dict):
        return {k: _strip(v) for k, v in doc.items() if k not in ("seconds", "elapsed_s", "command", "created")}
    if isinstance(doc, list):
        return [_strip(v) for v in doc]
    return doc


def _same(a, b, where):
    """The same document: every key, text, flag and count equal, every real number within 1e-4 relative (a
    worker process sums in its own order, and a held-out score amplifies that round-off to about 1e-5)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), where
        for k in a:
            _same(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    elif isinstance(a, float) and not isinstance(a, bool):
        assert a == pytest.approx(b, rel=1e-4, abs=1e-12, nan_ok=True), (where, a, b)
    else:
        assert a == b, (where, a, b)


@pytest.mark.slow
@pytest.mark.scorecard
def test_candidate_fits_on_a_cluster_give_the_same_diagnosis():
    """The G-CART story (a model that does not know the drive's current limit) diagnosed here and with its
    candidate fits on two worker processes of a local cluster: the same cause, parameters and scores."""
    distributed = pytest.importorskip("distributed")
    rset = steerid.read_set(EXAMPLE)
    plain = Model(steerid.fit_motor(rset).value.motor)  # without the limit fit-motor found
    model = steerid.fit_load(rset, plain).value.model
    lines = []
    here = steerid.diagnose(rset, model)
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        there = steerid.diagnose(rset, model, progress=lines.append, scheduler=cluster.scheduler_address)
    assert here.to_dict()["diagnosis"]["cause"] == "current-limit"
    _same(_strip(there.to_dict()), _strip(here.to_dict()), "diagnosis.yaml")
    assert lines[0].startswith("candidate fits on the Dask scheduler tcp://127.0.0.1")
    assert any("(on the cluster)" in ln for ln in lines)


def test_a_scheduler_that_is_not_there_is_a_clear_error():
    pytest.importorskip("distributed")
    with pytest.raises(InputError, match="--scheduler not-a-scheme://x: cannot connect"):
        steerid.diagnose(EXAMPLE, "configs/example-model.yaml", scheduler="not-a-scheme://x")
