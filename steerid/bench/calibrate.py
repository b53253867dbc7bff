"""``steerid calibrate-bench``: ratio table, transfer functions, inertia and delay compensation,
peak value control, from the bench experiments of one recording set (docs/calibrate-bench.md).

The inertia-compensation mass and the delay-compensation time are found two ways:

- **sweeps**: guidance sweeps run at several settings; the error of each (stiffness error for
  the mass, among sweeps without delay compensation; phase error for the delay, among sweeps
  at one inertia-compensation mass) and the optimum between the grid points;
- **model**: one guidance sweep (the uncompensated one when there is one) fitted with the bench
  model (moving mass, force loop, delay), whose optimum is then computed on the same bins.

The answer written as ``mass_kg`` / ``delay_ms`` is the sweeps' when the set has a grid, the
model's otherwise; both are reported.
"""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field, replace

import numpy as np

from ..core.recording import Recording, RecordingSet
from ..errors import NoAnswerError
from .criteria import (
    amplitude_deviation_nominal,
    delay_table,
    g_ff,
    harmonic_phase,
    optimum_between,
    phase_error,
    ratio_table,
    stiffness_error,
)
from .fit import BenchFit, fit_feedback, fit_guidance
from .structures import STRUCTURES, choose, fit_all, fit_structure, optimum, optimum_std
from .structures import delay_table as structure_delay_table
from .model import BenchModel
from .sim import feedback_run
from ..core.signal import uniform
from .tf import Bode, h1, sweep_table
from ..models.reprs import short_repr

BENCH_KINDS = ("ratio-sweep", "guidance-sweep", "feedback-sweep")
BOOTSTRAP = 30


@dataclass(frozen=True, eq=False)
class Guidance:
    """One guidance sweep: its settings, the G_FF bins of docs/calibrate-bench.md, an H1 Bode estimate, its table
    row."""

    id: str
    k_virt: float  # N/m
    mass_c: float  # kg
    t_dc: float  # s
    f: np.ndarray
    G: np.ndarray
    bode: Bode
    table: dict
    stiffness_error: float
    phase_error: float
    resampled: bool


@dataclass(frozen=True, eq=False)
class Feedback:
    """One feedback sweep: G_FB, the measured amplitude deviation and the PVC simulation."""

    id: str
    amplitude: float
    offset: float
    threshold: float
    bode: Bode
    deviation: tuple[float, float, int]  # measured: mean %, max %, peaks
    fit: BenchFit
    sim_t: np.ndarray
    sim_target: np.ndarray
    sim_without: np.ndarray
    sim_with: np.ndarray
    deviation_without: tuple[float, float, int]  # simulated on the fitted bench
    deviation_with: tuple[float, float, int]


@dataclass(frozen=True)
class GridOptimum:
    """The optimum between the grid points of sweeps run at several settings."""

    value: float
    settings: tuple[float, ...]
    errors: tuple[float, ...]
    ids: tuple[str, ...]
    at_edge: bool
    held: float = math.nan  # the other setting, held fixed across the group


@dataclass(frozen=True)
class StructureRow:
    """One force-loop structure tried on the sweep.

    Attributes
    ----------
    name : str
    misfit : float
        RMS |G_model - G| / k_virt over the bins.
    heldout : float
        The same of each band predicted by the fit on the other bands.
    mass : float
        The inertia-compensation mass its optimum puts (kg).
    delay : float
        The delay-compensation time it puts with that mass (s).
    """

    name: str
    misfit: float
    heldout: float
    mass: float
    delay: float


@dataclass(frozen=True, eq=False)
class ModelOptimum:
    """The one-sweep bench model's answers (the uncompensated guidance sweep fitted by the bench model).

    Attributes
    ----------
    id : str
        The sweep it was fitted to.
    fit : BenchFit
        The bench-model fit.
    mass : float
        Inertia-compensation mass (kg) the model puts at the optimum.
    mass_std : float
        Its standard error (kg).
    delay : float
        Delay-compensation time (s).
    delay_std : float
        Its standard error (s).
    table : list
        The frequency-dependent delay table [(Hz, s)].
    stiffness_error : tuple[float, float]
        The stiffness criterion: (uncompensated, with the mass).
    phase_error : tuple[float, float]
        The phase criterion: (uncompensated, with mass and delay).
    mass_direct : float
        The omega^2 term of G_FF by least squares: the cross-check (kg).
    withheld : str | None
        Why the model's figures are not answers (None: they are).
    structure : str
        The force loop's structure chosen by held-out bands (bench/structures.py).
    structures : tuple[StructureRow, ...]
        Every structure tried: its misfit, held-out band misfit and the mass it puts at the optimum.
    mass_std_jackknife : float
        The jackknife over the frequency bands of the mass (kg); ``mass_std`` is the larger of it and the
        bootstrap's.
    delay_std_jackknife : float
        The same of the delay (s).
    mass_std_structures : float
        Half the range of the masses the plausible structures put (kg): an uncompensated sweep fixes
        G_L k - m w^2, not how it splits into the loop and the mass.
    delay_std_structures : float
        The same of the delay (s).
    plausible : tuple[str, ...]
        The structures that explain the sweep (held-out misfit within MAX_MISFIT of the virtual stiffness).
    mass_std_sweeps : float
        With repeated uncompensated sweeps: the sample std of the masses the chosen structure puts on each
        (kg; nan with one sweep).
    delay_std_sweeps : float
        The same of the delay (s).
    sweeps : tuple[str, ...]
        The repeated sweeps it was checked over (empty with one).
    table_std : tuple[float, ...]
        Per breakpoint of ``table``, its std (s): the larger of the band jackknife and the plausible
        structures' spread.
    """

    id: str
    fit: BenchFit
    mass: float
    mass_std: float
    delay: float
    delay_std: float
    table: list
    stiffness_error: tuple[float, float]  # uncompensated, with the mass
    phase_error: tuple[float, float]  # uncompensated, with mass and delay
    mass_direct: float = math.nan  # the omega^2 term of G_FF by least squares: the cross-check
    withheld: str | None = None  # why the model's figures are not answers (None: they are)
    structure: str = "second-order"
    structures: tuple = ()
    mass_std_jackknife: float = math.nan
    delay_std_jackknife: float = math.nan
    mass_std_structures: float = math.nan
    delay_std_structures: float = math.nan
    plausible: tuple = ()
    mass_std_sweeps: float = math.nan
    delay_std_sweeps: float = math.nan
    sweeps: tuple = ()
    table_std: tuple = ()

    @property
    def usable(self) -> bool:
        """Whether the one-sweep model's answers are given (not withheld)."""
        return self.withheld is None


@dataclass(frozen=True, eq=False)
class BenchResult:
    """What calibrate-bench found.

    Attributes
    ----------
    ratio : list
        The steering ratio [(steering angle rad, ratio m/rad)].
    ratio_id : str | None
        The ratio sweep it came from.
    guidance : tuple[Guidance, ...]
        Every guidance sweep's transfer function and criteria.
    feedback : tuple[Feedback, ...]
        Every feedback sweep's transfer function and peak-value control.
    mass_grid : GridOptimum | None
        The inertia-compensation optimum from sweeps at several masses (None without them).
    delay_grid : GridOptimum | None
        The delay-compensation optimum from sweeps at several delays.
    table_grid : list | None
        The frequency-dependent delay table from the sweeps.
    model : ModelOptimum | None
        The one-sweep bench model's answers (None without an uncompensated sweep).
    notes : tuple[str, ...]
        What the calibration noticed.
    """

    __repr__ = short_repr  # (a field by its shape or length, not every sample)
    ratio: list  # (steering angle rad, ratio m/rad)
    ratio_id: str | None
    guidance: tuple[Guidance, ...]
    feedback: tuple[Feedback, ...]
    mass_grid: GridOptimum | None
    delay_grid: GridOptimum | None
    table_grid: list | None
    model: ModelOptimum | None
    notes: tuple[str, ...] = field(default_factory=tuple)

    @property
    def mass(self) -> tuple[float, str] | None:
        """The inertia-compensation mass (kg) and how it was found (``sweeps`` or ``model``), or None."""
        if self.mass_grid is not None:
            return self.mass_grid.value, "sweeps"
        return (self.model.mass, "model") if self.model and self.model.usable else None

    @property
    def delay(self) -> tuple[float, str] | None:
        """The delay-compensation time (s) and how it was found (``sweeps`` or ``model``), or None."""
        if self.delay_grid is not None:
            return self.delay_grid.value, "sweeps"
        return (self.model.delay, "model") if self.model and self.model.usable else None

    @property
    def table(self) -> tuple[list, str] | None:
        """The frequency-dependent delay table and how it was found (``sweeps`` or ``model``), or None."""
        if self.table_grid is not None:
            return self.table_grid, "sweeps"
        return (self.model.table, "model") if self.model and self.model.usable else None


def _guidance(r: Recording, notes: list) -> Guidance:
    comp = r.keys["compensation"]
    k = float(r.keys["virtual_stiffness_N_per_mm"]) * 1e3
    t, (x, fm), res = uniform(r.t, r["rack_position"], r["force_meas"])
    if res:
        notes.append(f"{r.id}: time not uniform, resampled at the median step for the FFT")
    f, G = g_ff(t, x, fm)
    if f.size < 5:
        raise NoAnswerError(
            f"experiment '{r.id}': fewer than 5 FFT bins between 0.5 and 4.5 Hz "
            f"(the record is {t[-1] - t[0]:.3g} s long)"
        )
    return Guidance(
        r.id,
        k,
        float(comp["inertia_mass_kg"]),
        float(comp["delay_ms"]) * 1e-3,
        f,
        G,
        h1(t, x, fm),
        sweep_table(f, G, k),
        stiffness_error(G, k),
        phase_error(G),
        res,
    )


def _on(f0: np.ndarray, f: np.ndarray, G: np.ndarray) -> np.ndarray:
    if f.shape == f0.shape and np.allclose(f, f0):
        return G
    return np.interp(f0, f, G.real) + 1j * np.interp(f0, f, G.imag)


def _grid(group: list[Guidance], setting: str, error: str, held: float) -> GridOptimum | None:
    vals = sorted({getattr(g, setting) for g in group})
    if len(vals) < 3:
        return None
    best = {}
    for g in group:  # repeated settings: the mean error
        best.setdefault(getattr(g, setting), []).append(g)
    s = np.array(vals)
    e = np.array([np.mean([getattr(g, error) for g in best[v]]) for v in vals])
    k = int(np.argmin(e))
    return GridOptimum(
        optimum_between(s, e),
        tuple(map(float, s)),
        tuple(map(float, e)),
        tuple(g.id for g in group),
        k in (0, len(s) - 1),
        held,
    )


def _mass_group(gs: list[Guidance]) -> list[Guidance]:
    return [g for g in gs if g.t_dc == 0.0]


def _delay_group(gs: list[Guidance]) -> tuple[list[Guidance], float]:
    by_mass = Counter(g.mass_c for g in gs if g.mass_c > 0)
    if not by_mass:
        return [], math.nan
    counts = {mc: len({g.t_dc for g in gs if g.mass_c == mc}) for mc in by_mass}
    mc = max(counts, key=lambda m: (counts[m], -m))
    return [g for g in gs if g.mass_c == mc], mc


def _model(g: Guidance, rng: np.random.Generator) -> ModelOptimum:
    """The one-sweep model's answer: the force loop's structure chosen from the sweep (bench/structures.py),
    its optimum compensation with the larger of the bootstrap's and the band jackknife's std; the
    second-order bench model beside it (the feedback sweeps and peak-value control are simulated on it)."""
    bf = fit_guidance(g.f, g.G, g.k_virt, g.mass_c, g.t_dc)
    f, k = g.f, g.k_virt
    fits = fit_all(f, g.G, k, g.mass_c, g.t_dc)
    ch = choose(fits)
    st, x = ch.structure, ch.x
    mass, delay = optimum(st, x, f, k)
    boot, jk = optimum_std(ch, f, g.G, k, g.mass_c, g.t_dc, rng, BOOTSTRAP)
    rows = tuple(
        StructureRow(sf.structure.name, sf.misfit, sf.heldout, *optimum(sf.structure, sf.x, f, k)) for sf in fits
    )
    # every structure that explains the sweep (held-out misfit within MAX_MISFIT): an uncompensated sweep fixes
    # G_L k - m w^2, not how it splits into the loop and the mass, and each split puts the optimum elsewhere; a
    # structure that fits at the noise can still split it wrongly (a frame mode above the band read as loop
    # dynamics: 4-16 of its bootstrap stds off), so their spread is part of the answer's uncertainty
    plausible = [r for r in rows if r.heldout <= MAX_MISFIT]
    plausible = plausible or [next(r for r in rows if r.name == st.name)]
    spread = (
        0.5 * (max(r.mass for r in plausible) - min(r.mass for r in plausible)),
        0.5 * (max(r.delay for r in plausible) - min(r.delay for r in plausible)),
    )
    mass_std, delay_std = float(max(boot[0], jk[0], spread[0])), float(max(boot[1], jk[1], spread[1]))
    direct = direct_mass(g)
    table = structure_delay_table(st, x, f, k, mass)
    # per breakpoint: the band jackknife of the chosen structure and the plausible structures' spread (each at
    # its own optimum mass), the larger
    mass_of = {r.name: r.mass for r in plausible}
    others = [
        structure_delay_table(sf.structure, sf.x, f, k, mass_of[sf.structure.name])
        for sf in fits
        if sf.structure.name in mass_of
    ]
    bands = [structure_delay_table(st, xb, f, k, mass) for xb in ch.band_x]
    table_std = []
    for i, _ in enumerate(table):
        vals = np.array([t[i][1] for t in others if len(t) == len(table)])
        jv = np.array([t[i][1] for t in bands if len(t) == len(table)])
        half = 0.5 * float(np.ptp(vals)) if vals.size else 0.0
        jstd = float(np.sqrt((jv.size - 1) / jv.size * np.sum((jv - jv.mean()) ** 2))) if jv.size > 1 else 0.0
        table_std.append(max(half, jstd))
    return ModelOptimum(
        g.id,
        bf,
        mass,
        mass_std,
        delay,
        delay_std,
        table,
        (stiffness_error(st.g_ff(x, f, k), k), stiffness_error(st.g_ff(x, f, k, mass), k)),
        (phase_error(st.g_ff(x, f, k)), phase_error(st.g_ff(x, f, k, mass, delay))),
        direct,
        _withheld(ch.misfit, mass, mass_std, delay, delay_std, direct),
        st.name,
        rows,
        float(jk[0]),
        float(jk[1]),
        float(spread[0]),
        float(spread[1]),
        tuple(r.name for r in plausible),
        table_std=tuple(table_std),
    )


def _over_repeats(mo: ModelOptimum, first: Guidance, others: list[Guidance]) -> ModelOptimum:
    """The model's answer checked over repeated uncompensated sweeps: the chosen structure fitted to each, the
    spread (sample std) of their optima joins the stated std; withheld again if it swamps the answer."""
    st = next(s for s in STRUCTURES if s.name == mo.structure)
    opts = [(mo.mass, mo.delay)]
    for g in others:
        sf = fit_structure(st, g.f, g.G, g.k_virt, g.mass_c, g.t_dc)
        if sf is not None:
            opts.append(optimum(st, sf.x, g.f, g.k_virt))
    if len(opts) < 2:
        return mo
    sd = np.std(np.array(opts), axis=0, ddof=1)
    mass_std, delay_std = max(mo.mass_std, float(sd[0])), max(mo.delay_std, float(sd[1]))
    misfit = next(r.misfit for r in mo.structures if r.name == mo.structure)
    withheld = mo.withheld or _withheld(misfit, mo.mass, mass_std, mo.delay, delay_std, mo.mass_direct)
    return replace(
        mo,
        mass_std=mass_std,
        delay_std=delay_std,
        mass_std_sweeps=float(sd[0]),
        delay_std_sweeps=float(sd[1]),
        sweeps=(first.id,) + tuple(g.id for g in others),
        withheld=withheld,
    )


MAX_MISFIT = 0.10  # RMS |G_model - G| / k_virt above which the bench model does not explain the sweep
AGREE = 2.0  # the model's mass within this factor of the omega^2 term of G_FF (the loop's own
# omega^2 terms move the optimum 10-20 % from it on a feed-forward + PI bench; a
# collapsed fit is orders of magnitude away)


def direct_mass(g: Guidance) -> float:
    """The mass in the omega^2 term of G_FF's real part, by least squares over the sweep's band (Re G ~
    k - (m - m_c) w^2 at low frequency): the order any bench model's mass must have. (The optimum
    compensation is not this mass: the force loop's own omega^2 terms move it, by 2 % on the shipped
    bench and 10-20 % on a feed-forward + PI loop; tests/test_bench_model_guard.py.)"""
    w = 2 * math.pi * g.f
    c = np.linalg.lstsq(np.column_stack([np.ones_like(w), w**2]), g.G.real, rcond=None)[0]
    return float(-(c[1] - g.mass_c * c[0] / g.k_virt))


def _withheld(misfit: float, mass: float, mass_std: float, delay: float, delay_std: float, direct: float) -> str | None:
    """Why the model's figures are no answer, or None."""
    if not misfit <= MAX_MISFIT:
        return (
            f"the bench model explains the sweep poorly (RMS misfit {100 * misfit:.3g} % of the virtual "
            f"stiffness, at most {100 * MAX_MISFIT:g} %): its structure is not this bench's"
        )
    if not (mass > 0 and mass_std < abs(mass)):
        return f"its inertia-compensation mass {mass:.4g} +- {mass_std:.2g} kg is not determined"
    if not (direct > 0 and direct / AGREE <= mass <= direct * AGREE):
        return (
            f"its inertia-compensation mass {mass:.4g} kg is not of the order of the omega^2 term of the "
            f"measured G_FF ({direct:.4g} kg; more than a factor {AGREE:g} apart): the fit has collapsed"
        )
    if not (delay_std < abs(delay)):
        return f"its delay-compensation time {delay * 1e3:.3g} +- {delay_std * 1e3:.2g} ms is not determined"
    return None


def _feedback(r: Recording, base: BenchModel | None, threshold_rel: float, notes: list) -> Feedback:
    amp, off = float(r.keys["amplitude_N"]), float(r.keys["offset_N"])
    thr = threshold_rel * amp
    t, (ref, meas), res = uniform(r.t, r["force_ref"], r["force_meas"])
    if res:
        notes.append(f"{r.id}: time not uniform, resampled at the median step")
    bode = h1(t, ref, meas)
    fb = fit_feedback(bode.f, bode.H, bode.coherence, base, fixed_guidance=base is not None)
    try:
        phase = harmonic_phase(t, ref, off)
    except ValueError as exc:
        raise NoAnswerError(f"experiment '{r.id}': {exc}") from None
    m = fb.model
    tg = np.arange(int(round((t[-1] - t[0]) / m.period)) + 1) * m.period
    h = amp * np.sin(np.interp(tg, t - t[0], phase))
    zero = np.zeros_like(tg)
    _, without = feedback_run(m, h, off, zero, False, thr)
    _, with_pvc = feedback_run(m, h, off, zero, True, thr)
    every = max(1, int(round(float(np.median(np.diff(t))) / m.period)))
    sl = slice(0, None, every)
    return Feedback(
        r.id,
        amp,
        off,
        thr,
        bode,
        amplitude_deviation_nominal(meas, thr, off, amp),
        fb,
        tg[sl],
        off + h[sl],
        without[sl],
        with_pvc[sl],
        amplitude_deviation_nominal(without, thr, off, amp),
        amplitude_deviation_nominal(with_pvc, thr, off, amp),
    )


def calibrate(rs: RecordingSet, pvc_threshold: float = 0.05, seed: int = 0) -> BenchResult:
    """Everything calibrate-bench reports for the bench experiments of ``rs``.

    Parameters
    ----------
    rs : the recording set (needs at least one ratio-, guidance- or feedback-sweep)
    pvc_threshold : the peak detector's threshold as a fraction of a feedback sweep's amplitude
    seed : seed of the bootstrap that gives the model optimum's standard deviation
    """
    if not 0 < pvc_threshold < 1:
        raise ValueError("pvc_threshold must be a fraction of the amplitude between 0 and 1")
    if not rs.of_kind(*BENCH_KINDS):
        raise NoAnswerError(
            f"{rs.manifest}: no bench experiments (kinds {', '.join(BENCH_KINDS)}); "
            f"this set has {', '.join(sorted(rs.kinds()))}"
        )
    notes: list[str] = []
    rng = np.random.Generator(np.random.PCG64(seed))
    ratio, ratio_id = [], None
    sweeps = rs.of_kind("ratio-sweep")
    if sweeps:
        r = sweeps[0]
        try:
            ratio = ratio_table(r["steering_angle"], r["rack_position"])
        except ValueError as exc:
            raise NoAnswerError(f"experiment '{r.id}': {exc}") from None
        ratio_id = r.id
        if len(sweeps) > 1:
            notes.append(f"ratio table from {r.id}; other ratio sweeps ignored: " + ", ".join(s.id for s in sweeps[1:]))
    gs = [_guidance(r, notes) for r in rs.of_kind("guidance-sweep")]
    mass_grid = _grid(_mass_group(gs), "mass_c", "stiffness_error", 0.0)
    dgroup, dmass = _delay_group(gs)
    delay_grid = _grid(dgroup, "t_dc", "phase_error", dmass) if dgroup else None
    table_grid = None
    if delay_grid is not None:
        f0 = dgroup[0].f
        by_delay: dict[float, list] = {}
        for g in dgroup:
            by_delay.setdefault(g.t_dc, []).append(_on(f0, g.f, g.G))
        table_grid = delay_table(f0, {d: np.mean(v, axis=0) for d, v in by_delay.items()})
    if table_grid is not None:
        lo, hi = delay_grid.settings[0], delay_grid.settings[-1]
        edge = [f"{fb:g}" for fb, d in table_grid if d <= lo + 1e-12 or d >= hi - 1e-12]
        if edge:
            notes.append(
                f"delay table: at {', '.join(edge)} Hz the best delay is at the edge of the sweeps' grid "
                f"({lo * 1e3:g}..{hi * 1e3:g} ms)"
            )
    for grid, what in ((mass_grid, "inertia-compensation mass"), (delay_grid, "delay-compensation time")):
        if grid is not None and grid.at_edge:
            notes.append(
                f"the best {what} of the sweeps is at the edge of their grid "
                f"({grid.settings[0]:g}..{grid.settings[-1]:g}); extend the grid to bracket it"
            )
    model = None
    if gs:
        plain = [g for g in gs if g.mass_c == 0.0 and g.t_dc == 0.0]
        model = _model(plain[0] if plain else gs[0], rng)
        same = [g for g in plain[1:] if g.k_virt == plain[0].k_virt]
        if same:
            model = _over_repeats(model, plain[0], same)
        if not plain:
            notes.append(
                f"no uncompensated guidance sweep; the bench model is fitted to {gs[0].id} with its compensation"
            )
    if model is not None and not model.usable:
        notes.append(f"the model-based mass and delay (sweep {model.id}) are withheld: {model.withheld}")
    base = model.fit.model if model else None
    fbs = tuple(_feedback(r, base, pvc_threshold, notes) for r in rs.of_kind("feedback-sweep"))
    return BenchResult(ratio, ratio_id, tuple(gs), fbs, mass_grid, delay_grid, table_grid, model, tuple(notes))
