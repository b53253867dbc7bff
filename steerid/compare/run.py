"""The free run of a model on every loaded experiment of a set, nothing refitted.

Examples
--------
>>> from steerid.io.recordings import read_set
>>> from steerid.io.models import read_model
>>> c = compare_model(read_set("recordings/example"), read_model("configs/example-model.yaml"))
>>> c.runs[0].id, c.runs[0].position_fit_pct > 99, c.adequacy.adequate
('ol-04V', True, True)
"""

from __future__ import annotations

from dataclasses import dataclass

from dataclasses import replace

import numpy as np

from ..core.adequacy import Adequacy, Fitted, assess, judged_runs, set_signal
from ..core.freerun import FreeRun, free_run, judged_signal, kstep, summary_figures, warnings_of
from ..core.load_data import select
from ..core.recording import RecordingSet
from ..core.repeat import groups, reaches
from ..errors import InputError
from ..models.params import LoadParams, Model
from ..models.reprs import short_repr


@dataclass(frozen=True, eq=False)
class Comparison:
    """The free runs of one model on one set.

    Attributes
    ----------
    model : Model
        The model simulated.
    runs : tuple of FreeRun
        One per loaded experiment (fitted kinds and closed-loop logs driven by their logged input).
    effort : bool
        The experiments are driven by an applied effort, not a voltage.
    warnings : tuple of str
        Experiments the model does not reproduce.
    ksteps : tuple of FreeRun
        The k-step predictions (``horizon_s``), one per experiment; empty without a horizon.
    adequacy : Adequacy or None
        The model judged by the one adequacy rule, nothing held out (:mod:`steerid.core.adequacy`).
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)

    model: Model
    runs: tuple[FreeRun, ...]
    effort: bool
    warnings: tuple[str, ...]
    ksteps: tuple[FreeRun, ...] = ()
    adequacy: Adequacy | None = None

    def summary(self) -> str:
        """The lines ``steerid compare`` prints: free-run fit per experiment and the medians."""
        lines = ["free run (simulated from each experiment's start, never restarted):"]
        for r in self.runs:
            moving = [abs(s.predicted - s.measured) / abs(s.measured) for s in r.steady_speeds if abs(s.measured) > 0]
            ss = f", {len(r.steady_speeds)} steady speeds, worst {100 * max(moving):.1f} % off" if moving else ""
            lines.append(
                f"  {r.id:18s} position {r.position_fit_pct:7.2f} %  speed {r.speed_fit_pct:7.2f} %  "
                f"(judged on {r.judged_on}){ss}"
            )
        med = summary_figures(list(self.runs))
        lines.append(
            f"  median fit {med['median_fit_pct']:.2f} % (position {med['median_position_fit_pct']:.2f} %, "
            f"speed {med['median_speed_fit_pct']:.2f} %)"
        )
        if self.ksteps:
            lines.append(f"k-step prediction (restarted from the measured state every {self.ksteps[0].horizon_s:g} s):")
            for r in self.ksteps:
                lines.append(
                    f"  {r.id:18s} position {r.position_fit_pct:7.2f} %  speed {r.speed_fit_pct:7.2f} %  "
                    f"(judged on {r.judged_on})"
                )
        if self.adequacy is not None:
            lines.append(f"  {self.adequacy.line()}")
        return "\n".join(lines)


def compare_model(
    rset: RecordingSet, model: Model, horizon_s: float | None = None, load_std: dict | None = None
) -> Comparison:
    """The free run of ``model`` on every loaded experiment of ``rset`` (module docstring); with ``horizon_s`` also
    the k-step prediction of that horizon. ``load_std``: the load terms' standard errors (the model file's), whose
    share the adequacy's floors include."""
    if model.load is None:
        raise InputError(
            f"{rset.manifest}: the model has no load block: compare needs a fitted model "
            f"(model.yaml of fit-load or diagnosis.yaml)"
        )
    if horizon_s is not None and not (horizon_s > 0 and np.isfinite(horizon_s)):
        raise InputError(f"--horizon-s {horizon_s!r}: a positive number of seconds")
    data = select(rset, model if model.motor is not None else None)
    q = rset.rig.position_quantum if not rset.rig.linear else None
    exps = data.fitted + data.validation
    runs = tuple(free_run(model, d, data.effort, q) for d in exps)
    ksteps = tuple(kstep(model, d, data.effort, q, horizon_s) for d in exps) if horizon_s is not None else ()
    judged, floors = judged_runs(model, exps, data.effort, q, horizon_s, runs=runs, fitted=_fitted(model, load_std))
    linear = rset.rig.linear
    adequacy = assess(
        judged,
        floors,
        set_signal(judged),
        linear,
        0.0,
        0.0,
        None,
        reaches(groups(exps), lambda d: judged_signal(d, linear)),
    )
    return Comparison(model, runs, data.effort, tuple(warnings_of(runs)), ksteps, adequacy)


def _fitted(model: Model, load_std: dict | None) -> Fitted | None:
    """The load terms and their standard errors as independent (what a model file keeps of the fit)."""
    names = [k for k in ("J", "b", "Tc") if (load_std or {}).get(k)]
    if not names or model.load is None:
        return None

    def model_of(x):
        return replace(model, load=LoadParams(**{**vars(model.load), **dict(zip(names, map(float, x)))}))

    return Fitted(
        model_of, np.array([getattr(model.load, k) for k in names]), np.diag([float(load_std[k]) ** 2 for k in names])
    )
