"""The free run of a model on every loaded experiment of a set, nothing refitted.

Examples
--------
>>> from steerid.io.recordings import read_set
>>> from steerid.io.models import read_model
>>> c = compare_model(read_model("configs/example-model.yaml"), read_set("recordings/example"))
>>> c.runs[0].id, c.runs[0].position_fit_pct > 99
('ol-04V', True)
"""

from __future__ import annotations

from dataclasses import dataclass

from ..core.freerun import FreeRun, free_run, summary_figures, warnings_of
from ..core.load_data import select
from ..core.recording import RecordingSet
from ..errors import InputError
from ..models.params import Model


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
    """

    model: Model
    runs: tuple[FreeRun, ...]
    effort: bool
    warnings: tuple[str, ...]

    def summary(self) -> str:
        """The lines ``steerid compare`` prints: free-run fit per experiment and the medians."""
        lines = ["free run (simulated from each experiment's start, never restarted):"]
        for r in self.runs:
            moving = [abs(s.predicted - s.measured) / abs(s.measured) for s in r.steady_speeds if abs(s.measured) > 0]
            ss = f", {len(r.steady_speeds)} steady speeds, worst {100 * max(moving):.1f} % off" if moving else ""
            lines.append(f"  {r.id:18s} position {r.position_fit_pct:7.2f} %  speed {r.speed_fit_pct:7.2f} %  "
                         f"(judged on {r.judged_on}){ss}")
        med = summary_figures(list(self.runs))
        lines.append(f"  median fit {med['median_fit_pct']:.2f} % (position {med['median_position_fit_pct']:.2f} %, "
                     f"speed {med['median_speed_fit_pct']:.2f} %)")
        return "\n".join(lines)


def compare_model(model: Model, rset: RecordingSet) -> Comparison:
    """The free run of ``model`` on every loaded experiment of ``rset`` (module docstring)."""
    if model.load is None:
        raise InputError(f"{rset.manifest}: the model has no load block: compare needs a fitted model "
                         f"(model.yaml of fit-load or diagnosis.yaml)")
    data = select(rset, model if model.motor is not None else None)
    q = rset.rig.position_quantum if not rset.rig.linear else None
    runs = tuple(free_run(model, d, data.effort, q) for d in data.fitted + data.validation)
    return Comparison(model, runs, data.effort, tuple(warnings_of(runs)))
