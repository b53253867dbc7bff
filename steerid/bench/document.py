"""bench.yaml: the keys scripts read (docs/cli.md) and the tables behind them (Haas et al. tables 3, 5, 6)."""

from __future__ import annotations

import math

import numpy as np

from .calibrate import BenchResult, Feedback, GridOptimum
from .fit import BenchFit
from .model import YAML_FIELDS, bench_to_yaml


def _fit_doc(bf: BenchFit) -> dict:
    scale = {attr: (name, s) for name, attr, s in YAML_FIELDS}
    r = bf.result
    out = {}
    for i, n in enumerate(r.names):
        name, s = scale[n]
        out[name] = {"value": float(r.x[i] / s), "std": float(r.std[i] / s)}
    return {
        "fitted": out,
        "misfit_rms_rel": bf.misfit,
        "correlations": {
            f"{a}~{b}": float(r.corr[i, j])
            for i, a in enumerate(r.names)
            for j, b in enumerate(r.names)
            if j > i and abs(r.corr[i, j]) > 0.9
        },
    }


def _grid_doc(g: GridOptimum | None, setting: str, scale: float, error: str, held: str | None) -> dict | None:
    if g is None:
        return None
    doc = {
        setting: g.value / scale,
        "settings": [{setting: s / scale, error: e} for s, e in zip(g.settings, g.errors)],
        "experiments": list(g.ids),
        "at_edge_of_grid": g.at_edge,
    }
    if held:
        doc[held] = g.held
    return doc


def _table(rows, scale=1e3) -> list[dict]:
    return [{"frequency_Hz": float(f), "delay_ms": float(d * scale)} for f, d in rows]


def _bode(b, scale: float = 1.0) -> list[dict]:
    """An H1 estimate as rows: frequency, magnitude (divided by ``scale``), phase, coherence."""
    return [
        {
            "frequency_Hz": float(f),
            "magnitude": float(abs(h) / scale),
            "phase_deg": float(np.degrees(np.angle(h))),
            "coherence": float(c),
        }
        for f, h, c in zip(b.f, b.H, b.coherence)
    ]


def _feedback(fb: Feedback) -> dict:
    def dev(d):
        return {"mean_pct": d[0], "max_pct": d[1], "peaks": d[2]}

    return {
        "id": fb.id,
        "amplitude_N": fb.amplitude,
        "offset_N": fb.offset,
        "threshold_N": fb.threshold,
        "measured": dev(fb.deviation),
        "simulated_without_pvc": dev(fb.deviation_without),
        "simulated_with_pvc": dev(fb.deviation_with),
        "resonance_Hz": float(fb.bode.f[int(abs(fb.bode.H).argmax())]),
        "resonance_gain": float(abs(fb.bode.H).max()),
        "bench_fit": _fit_doc(fb.fit),
        "g_fb": _bode(fb.bode),
    }


def bench_doc(res: BenchResult) -> dict:
    """bench.yaml's document from a calibration (docs/cli.md's keys, then the evidence)."""
    doc: dict = {}
    mass, delay, table = res.mass, res.delay, res.table
    mo = res.model
    ic = {
        "mass_kg": mass[0] if mass else None,
        "method": mass[1] if mass else None,
        "from_sweeps": _grid_doc(res.mass_grid, "mass_kg", 1.0, "stiffness_error", None),
        "from_model": None
        if mo is None
        else {
            "mass_kg": mo.mass if mo.usable else None,
            "std_kg": mo.mass_std if mo.usable else None,
            "std_jackknife_kg": mo.mass_std_jackknife,
            "std_structures_kg": mo.mass_std_structures,
            "std_sweeps_kg": mo.mass_std_sweeps,
            "repeated_sweeps": list(mo.sweeps),
            "experiment": mo.id,
            "structure": mo.structure,
            "direct_mass_kg": mo.mass_direct,
            "withheld": mo.withheld,
            "fitted_mass_kg": mo.mass,
            "stiffness_error_uncompensated": mo.stiffness_error[0],
            "stiffness_error_compensated": mo.stiffness_error[1],
            "reduction_pct": 100 * (1 - mo.stiffness_error[1] / mo.stiffness_error[0]),
        },
    }
    dc = {
        "delay_ms": delay[0] * 1e3 if delay else None,
        "method": delay[1] if delay else None,
        "table": _table(table[0]) if table else [],
        "from_sweeps": _grid_doc(res.delay_grid, "delay_ms", 1e-3, "phase_error", "inertia_mass_kg"),
        "from_model": None
        if mo is None
        else {
            "delay_ms": mo.delay * 1e3 if mo.usable else None,
            "std_ms": mo.delay_std * 1e3 if mo.usable else None,
            "std_jackknife_ms": mo.delay_std_jackknife * 1e3,
            "std_structures_ms": mo.delay_std_structures * 1e3,
            "std_sweeps_ms": mo.delay_std_sweeps * 1e3,
            "structure": mo.structure,
            "table": (
                [dict(row, std_ms=float(sd * 1e3)) for row, sd in zip(_table(mo.table), mo.table_std)]
                if mo.usable
                else []
            ),
            "withheld": mo.withheld,
            "with_inertia_mass_kg": mo.mass,
            "phase_error_uncompensated": mo.phase_error[0],
            "phase_error_compensated": mo.phase_error[1],
            "reduction_pct": 100 * (1 - mo.phase_error[1] / mo.phase_error[0]),
        },
    }
    if res.table_grid is not None and mo is not None:
        dc["from_sweeps"]["table"] = _table(res.table_grid)
    doc["inertia_compensation"] = ic
    doc["delay_compensation"] = dc
    doc["ratio"] = {
        "experiment": res.ratio_id,
        "table": [{"steering_angle_deg": math.degrees(a), "ratio_mm_per_rad": r * 1e3} for a, r in res.ratio],
    }
    gs = list(res.guidance)
    plain = [g for g in gs if g.mass_c == 0 and g.t_dc == 0]
    ref = plain[0] if plain else None
    rows = []
    for g in gs:
        row = {
            "id": g.id,
            "virtual_stiffness_N_per_mm": g.k_virt / 1e3,
            "inertia_mass_kg": g.mass_c,
            "delay_ms": g.t_dc * 1e3,
            "stiffness_error": g.stiffness_error,
            "phase_error": g.phase_error,
            **g.table,
            "g_ff_over_k_virt": _bode(g.bode, g.k_virt),
        }
        if ref is not None and g is not ref:
            row["stiffness_error_reduction_pct"] = 100 * (1 - g.stiffness_error / ref.stiffness_error)
            row["phase_error_reduction_pct"] = 100 * (1 - g.phase_error / ref.phase_error)
        rows.append(row)
    doc["guidance_sweeps"] = rows
    doc["feedback_sweeps"] = [_feedback(fb) for fb in res.feedback]
    if mo is not None:
        doc["bench_model"] = {
            "experiment": mo.id,
            **_fit_doc(mo.fit),
            "parameters": bench_to_yaml(mo.fit.model),
            "structure_selection": {
                "chosen": mo.structure,
                "method": "held-out frequency bands (4), the fewest parameters within 10 % of the best held-out misfit",
                "plausible": list(mo.plausible),
                "structures": [
                    {
                        "name": r.name,
                        "misfit": r.misfit,
                        "heldout_misfit": r.heldout,
                        "mass_kg": r.mass,
                        "delay_ms": r.delay * 1e3,
                    }
                    for r in mo.structures
                ],
            },
        }
    doc["criteria"] = {
        "band_Hz": [0.5, 4.5],
        "stiffness_error": "sum over FFT bins of (|G_FF|/k_virt - 1)^2",
        "phase_error": "sum over FFT bins of (arg G_FF)^2, rad^2",
        "delay_table": "per breakpoint, bins within +-0.25 Hz",
    }
    doc["notes"] = list(res.notes)
    return doc


def bench_lines(res: BenchResult) -> list[str]:
    """What calibrate-bench prints."""
    lines = []
    if res.mass:
        lines.append(f"inertia compensation: {res.mass[0]:.1f} kg ({res.mass[1]})")
    if res.delay:
        lines.append(f"delay compensation: {res.delay[0] * 1e3:.2f} ms ({res.delay[1]})")
    for fb in res.feedback:
        lines.append(
            f"{fb.id}: amplitude deviation {fb.deviation[0]:.1f} % measured; simulated "
            f"{fb.deviation_without[0]:.1f} % without, {fb.deviation_with[0]:.1f} % with peak value control"
        )
    return lines
