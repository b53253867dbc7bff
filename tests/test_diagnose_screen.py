"""diagnose on a set of many experiments: the candidates' starts and first fits on a screen of every k-th
experiment, polished on all the data, give the answer the unscreened search gives."""

import pytest

from steerid.diagnosis import search
from steerid.diagnosis.run import diagnose
from steerid.io.recordings import read_set
from steerid.load.fit import fit_load
from support.effort_logs import effort_logs


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_screened_search_names_what_the_full_search_names(tmp_path, monkeypatch):
    # the screen from 12 logs on, of every second one (its rules as from 24, every k-th: the same path at half the
    # suite's time); 12 logs of three 1 s torque steps
    monkeypatch.setattr(search, "SCREEN_MIN_EXPS", 12)
    monkeypatch.setattr(search, "SCREEN_EXPS", 6)
    rset = read_set(effort_logs(tmp_path / "logs", 12, seed=3, steps=3, step_s=1.0))
    model = fit_load(rset).model
    lines = []
    screened = diagnose(rset, model, max_effects=1, progress=lines.append)
    assert any("of the screen's experiments" in ln for ln in lines)  # (the screened path was taken)
    monkeypatch.setattr(search, "SCREEN_MIN_EXPS", 10**6)
    full = diagnose(rset, model, max_effects=1)
    # a constant load and friction per direction are the same torque here: either, the other tied
    named = {screened.cause, *screened.rounds[0].ties}
    assert screened.cause in ("asymmetric-friction", "constant-load") and named == {full.cause, *full.rounds[0].ties}
    for s_c, f_c in zip(
        sorted(screened.rounds[0].candidates, key=lambda c: c.name),
        sorted(full.rounds[0].candidates, key=lambda c: c.name),
    ):
        assert s_c.name == f_c.name and s_c.status == f_c.status
        if s_c.name in named:
            for k, v in f_c.parameters.items():
                assert abs(s_c.parameters[k] - v) <= 1e-3 * abs(v) + 3 * f_c.std[k], (s_c.name, k)
    assert abs(screened.after - full.after) <= 0.02 * full.after


@pytest.mark.slow
@pytest.mark.scorecard
def test_a_screened_search_reports_its_winner_converged_on_all_the_data(tmp_path, monkeypatch):
    # backlash (0.02 rad, a third of the inertia before it) on 12 logs of the same torque steps: the candidates'
    # polish stops at POLISH_NFEV short of backlash's optimum on all the data (0.0208 against 0.0210 here), and the
    # winner is then carried to it: its parameters are the unscreened search's
    monkeypatch.setattr(search, "SCREEN_MIN_EXPS", 12)
    monkeypatch.setattr(search, "SCREEN_EXPS", 6)
    truth = {"Tcl_neg": 0.03, "gap": 0.02, "bodies": 2, "Jm": 1e-3}
    rset = read_set(effort_logs(tmp_path / "logs", 12, seed=3, steps=3, step_s=1.0, truth=truth))
    model = fit_load(rset).model
    screened = diagnose(rset, model, max_effects=1)
    monkeypatch.setattr(search, "SCREEN_MIN_EXPS", 10**6)
    full = diagnose(rset, model, max_effects=1)
    assert screened.cause == full.cause == "backlash"
    for k, v in full.parameters.items():
        assert abs(screened.parameters[k] - v) <= 1e-3 * abs(v), (k, screened.parameters[k], v)
    assert abs(screened.parameters["backlash"] - 0.02) <= 0.1 * 0.02
