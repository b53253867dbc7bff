"""The rig's repeatability: how well the best time-invariant model could do on replicate experiments.

Replicates are experiments of the same kind whose inputs agree sample for sample within their
quantisation and noise (all but one sample in a thousand differ by at most :data:`SAME_INPUT` of
the input's range plus six times the two logs' sample noise, robustly from their sample-to-sample
changes) on the same time grid. A model
that is the same on every run can at best predict a
replicate as the others ran, so the rig's run-to-run differences (friction that changes with
temperature, a load that moves) are an error no model of the kind diagnose fits can remove. The
floor is measured as the held-out error is (:mod:`steerid.diagnosis.search`), on the signal the
verdict judges: the position error over the same shots (windows of a long log restart at the logged
position) or the speed error over them, each replicate against the mean of the other replicates of its
group, leave-one-out. :func:`reaches` gives the same comparison over each whole experiment as a fit %
(MATLAB ``compare``'s figure): what a model's free run of a replicate cannot be expected to beat.

Examples
--------
>>> import numpy as np
>>> same_input(np.array([0.0, 1.0, 1.0]), np.array([0.0, 1.0, 1.001]))
True
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .load_data import ExpData
from .shots import Shot
from .signal import fit_percent

SAME_INPUT = 0.01


@dataclass(frozen=True)
class Repeatability:
    """The replicate groups of a set and the error they allow.

    Attributes
    ----------
    floor : float
        The held-out RMS the replicates allow on ``signal`` (rad or m, rad/s or m/s); 0 without replicates.
    groups : tuple of tuple of str
        The experiment ids of every group of two or more replicates.
    samples : int
        The samples the floor is measured on.
    signal : str
        ``position`` or ``speed``.
    """

    floor: float
    groups: tuple[tuple[str, ...], ...]
    samples: int
    signal: str = "position"

    def as_dict(self) -> dict:
        """The repeatability floor as diagnosis.yaml writes it."""
        return {
            "value": self.floor,
            "groups": [list(g) for g in self.groups],
            "samples": self.samples,
            "signal": self.signal,
            "measure": f"held-out {self.signal} RMS of each replicate against the mean of its group's others, "
            "over the diagnosis' shots",
        }


def same_input(a: np.ndarray, b: np.ndarray, noise_a: float | None = None, noise_b: float | None = None) -> bool:
    """The same input sequence within its quantisation and noise (see the module docstring); ``noise_a``,
    ``noise_b``: each log's sample noise where it is known already (:func:`_noise`)."""
    if a.shape != b.shape:
        return False
    span = max(float(np.max(np.abs(a))), float(np.max(np.abs(b))))
    if span == 0.0:
        return True
    # each log's own sample noise, robustly from its sample-to-sample changes (a held or smooth input changes by
    # its noise alone between most samples)
    noise = math.hypot(_noise(a) if noise_a is None else noise_a, _noise(b) if noise_b is None else noise_b)
    tol = SAME_INPUT * span + 6.0 * noise
    # a cheap refusal first, exact: if more of PROBE evenly spaced samples differ by more than the tolerance than
    # the 0.1 % (and one for the quantile's interpolation) all samples may, the 0.999 quantile is above it
    k = np.linspace(0, a.size - 1, min(PROBE, a.size)).astype(np.int64)
    if int(np.count_nonzero(np.abs(a[k] - b[k]) > tol)) > 1e-3 * (a.size - 1) + 1:
        return False
    # all but the odd single-sample spike (one in a thousand) agree within noise and the quantisation share
    return float(np.quantile(np.abs(a - b), 0.999)) <= tol


PROBE = 64


def _noise(x: np.ndarray) -> float:
    dx = np.diff(x)
    return 1.4826 * float(np.median(np.abs(dx - np.median(dx)))) / math.sqrt(2.0) if dx.size else 0.0


def groups(data: tuple[ExpData, ...]) -> list[list[ExpData]]:
    """Groups of two or more replicates (same kind, same time grid, same input). Each log's noise is
    measured once, not once for every pair it is compared in."""
    out: list[list[ExpData]] = []
    noise: dict[int, float] = {}

    def noise_of(d: ExpData) -> float:
        if id(d) not in noise:
            noise[id(d)] = _noise(d.u)
        return noise[id(d)]

    for d in data:
        for g in out:
            r = g[0]
            if (
                r.kind == d.kind
                and len(r.t) == len(d.t)
                and np.allclose(r.t - r.t[0], d.t - d.t[0], atol=1e-6 * float(r.t[-1] - r.t[0]))
                and same_input(r.u, d.u, noise_of(r), noise_of(d))
            ):
                g.append(d)
                break
        else:
            out.append([d])
    return [g for g in out if len(g) >= 2]


def repeatability(
    data: tuple[ExpData, ...],
    shots: list[Shot],
    signal: str = "position",
    reps: list[list[ExpData]] | None = None,
    tau: float = 0.0,
) -> Repeatability:
    """The repeatability floor of ``data`` over ``shots`` (:func:`steerid.core.load_data.make_shots` of it) on
    ``signal``; ``reps``: the replicate groups where they are known already (:func:`groups`). On speed, a held-out
    stretch starts at the replicate's own speed and relaxes, with the model's time constant ``tau``, toward what
    the others run: the difference of the replicate to the mean of the others, less its value at the stretch's
    start decaying with ``tau``."""
    reps = groups(data) if reps is None else reps
    if not reps:
        return Repeatability(0.0, (), 0, signal)
    sq, n = 0.0, 0
    for g in reps:
        ids = [d.id for d in g]
        # every replicate's displacement from each of its shots' start, or its speed (the shots of replicates
        # coincide)
        own = sorted((s for s in shots if s.exp == ids[0]), key=lambda s: s.start)
        anchor = 0
        for s in own:
            a, m = s.start, len(s.t)
            if not s.link or s.start == 0:
                anchor = a  # a stretch starts: its speed is fitted, the chained windows run on
            if signal == "speed":
                w = np.array([d.st.speed[a : a + m] for d in g])
                w0 = np.array([d.st.speed[anchor] for d in g])
                decay = np.exp(-(g[0].t[a : a + m] - g[0].t[anchor]) / tau) if tau > 0 else np.zeros(m)
            else:
                disp = np.array([d.y[a : a + m] - d.y[a] for d in g])[:, 1:]
            k = len(g)
            total = disp.sum(axis=0) if signal != "speed" else None
            for i in range(k):
                if signal == "speed":
                    others = (w.sum(axis=0) - w[i]) / (k - 1)
                    start = w0[i] - (w0.sum() - w0[i]) / (k - 1)
                    r = ((w[i] - others) - start * decay)[1:]
                else:
                    other = (total - disp[i]) / (k - 1)
                    r = disp[i] - other
                sq += float(r @ r)
                n += r.size
    floor = math.sqrt(sq / n) if n else 0.0
    return Repeatability(floor, tuple(tuple(d.id for d in g) for g in reps), n, signal)


def reaches(reps: list[list[ExpData]], signal_of) -> dict[str, float]:
    """The fit % each replicate's group reaches: per experiment id, the lowest over its group of each replicate's
    fit % (MATLAB ``compare``'s NRMSE figure) against the mean of the group's others, over the whole
    experiment, on the signal ``signal_of(d)`` names (``position``: the displacement from its start)."""
    out: dict[str, float] = {}
    for g in reps:
        sig = [d.st.speed if signal_of(d) == "speed" else d.y - d.y[0] for d in g]
        k = len(g)
        total = np.sum(sig, axis=0)
        worst = min(float(fit_percent(sig[i], (total - sig[i]) / (k - 1))) for i in range(k))
        out.update({d.id: worst for d in g})
    return out
