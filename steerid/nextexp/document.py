"""next-plan.yaml: a plan ``steerid simulate`` runs (and the rig's operator follows), with its predictions."""

from __future__ import annotations

from .. import effects
from ..io.models import MOTOR_UNITS
from .search import NextPlan

UNITS = {"J": "kg_m2", "b": "N_m_s_per_rad", "Tc": "N_m"}


def level_unit(p: NextPlan) -> str:
    """The unit of a candidate's level: V, or the effort's N m (N on a linear axis)."""
    if not p.effort:
        return "V"
    return "N" if p.rig.get("axis") == "linear" else "N m"


def _pos(p: NextPlan) -> str:
    """The unit of a position in the plan: m on a linear axis, else rad at the motor shaft."""
    return "m" if p.rig.get("axis") == "linear" else "rad (motor shaft)"


def _entry(p: NextPlan, c, eid: str) -> dict:
    """The :class:`~steerid.nextexp.search.ExperimentCandidate` ``c`` as an entry of simulate's plan: an open-loop
    step or effort pulse's ``sequence``, a slow
    ramp's ``ramp_V_per_s`` and ``duration_s`` (a loaded-breakaway)."""
    if c.kind == "loaded-breakaway":
        return {
            "kind": c.kind,
            "id": eid,
            "start_rad": float(c.start_rad),
            "rate_hz": float(p.rate_hz),
            "ramp_V_per_s": float(c.ramp_V_per_s),
            "duration_s": float(c.duration_s),
            "notes": f"from rest at {c.start_rad:.4g} rad (motor shaft), the voltage raised at {c.ramp_V_per_s:g} "
            f"V/s to {c.voltage_V:.3g} V, past the break-away; {c.purpose}",
        }
    if c.kind == "closed-loop":
        return {
            "kind": c.kind,
            "id": eid,
            "start_rad": float(c.start_rad),
            "rate_hz": float(p.rate_hz),
            "duration_s": float(c.duration_s),
            "controller": dict(c.controller or {}),
            "targets": [[float(a), float(b)] for a, b in c.targets],
            "notes": f"the position loop closed with the set's controller: a move of {c.voltage_V:g} out from "
            f"{c.start_rad:.4g} {_pos(p)} and back, both ways, each held {c.hold_s:g} s; "
            + (f"for the {c.purpose}" if c.purpose == "parameters" else c.purpose),
        }
    u = level_unit(p)
    what = f"{c.voltage_V:g} {u} pulses of {c.hold_s:g} s both ways; "
    if c.sweep is not None:
        what = (
            f"a square sweep of +-{c.voltage_V:g} {u} half-waves from {c.sweep[0]:g} to {c.sweep[1]:g} Hz over "
            f"{c.hold_s:g} s; "
        )
    return {
        "kind": c.kind,
        "id": eid,
        "start_rad": float(c.start_rad),
        "rate_hz": float(p.rate_hz),
        "sequence": [[float(v), float(d)] for v, d in c.sequence],
        "notes": what
        + (
            f"moves the motor shaft {c.span_rad:.3g} rad peak to peak on the model; for the {c.purpose}"
            if c.purpose == "parameters"
            else c.purpose
        ),
    }


def plan_doc(p: NextPlan, set_name: str) -> dict:
    """The document: ``name``, ``seed``, ``rig``, ``experiments`` (simulate's plan format) and ``prediction``."""
    exps = [_entry(p, c, f"next-{i + 1:02d}") for i, c in enumerate(p.chosen)]
    params = {}
    for k, v, a, b in zip(p.names, p.values, p.std_now, p.std_after):
        params[k] = {
            "value": float(v),
            "unit": UNITS.get(k, ""),
            "std_now": float(a),
            "std_after": float(b),
            "reduction_pct": float(100.0 * (1.0 - b / a)) if a > 0 else 0.0,
        }
    for k, v, a, b in zip(p.effect_names, p.effect_values, p.effect_std_now, p.effect_std_after):
        eff, par = k.split(".", 1)
        e = effects.get(eff)
        params[k] = {
            "value": float(v),
            "unit": e.units[e.params.index(par)] if par in e.params else "",
            "std_now": float(a),
            "std_after": float(b),
            "reduction_pct": float(100.0 * (1.0 - b / a)) if a > 0 else 0.0,
            "fit": "diagnose (the effect and the load terms together, white noise s^2 (J'J)^-1)",
            "in_criterion": par not in e.signed,
        }
    return {
        "name": f"{set_name}-next",
        "seed": 1,
        "rig": dict(p.rig),
        "experiments": exps,
        "budget_s": p.budget_s,
        "used_s": p.used_s,
        "prediction": {
            "parameters": params,
            "criterion": "the worst relative standard error (std / |value|) of the load's J, b and Tc"
            + (" and of the found effects' parameters that cannot be negative" if p.effect_names else "")
            + ", lowered greedily per second of rig time",
            "criterion_now": p.criterion_now,
            "criterion_after": p.criterion_after,
            "definition": "standard errors of the output-error fit fit-load solves (the data part, std_data): "
            "s^2 (J'J_now + J'J_new)^-1 from the model's sensitivities on the set's experiments and "
            "on the proposed ones; s^2 the refit's residual level predicted from white encoder "
            "noise (noise_rad) and the logged voltage's noise (noise_V) averaged over each held level"
            + (
                "; effort logs in fit-load's shooting windows, the logged effort the input as it is" if p.effort else ""
            ),
            "noise_rad": p.noise_rad,
            "noise_V": p.noise_V,
            "travel_rad": [float(p.travel_rad[0]), float(p.travel_rad[1])],
            "causes": [
                {
                    "causes": list(pr.causes),
                    "separation_now": pr.separation_now,
                    "separation_after": pr.separation_after,
                    "separation_range": [float(pr.separation_range[0]), float(pr.separation_range[1])],
                    "separable": pr.separable,
                    "reason": pr.reason,
                    "rival_parameters": pr.rival_parameters,
                    **(
                        {
                            "experiment": next(
                                f"next-{i + 1:02d}"
                                for i, c in enumerate(p.chosen)
                                if c.purpose.startswith("separates") and pr.causes[1] in c.purpose
                            )
                        }
                        if pr.separable and any(pr.causes[1] in c.purpose for c in p.chosen)
                        else {}
                    ),
                }
                for pr in p.pairs
            ],
            "noise_floor_rad": p.floor_rad,
            "separation_unit": "RMS difference of the two models' positions over the experiment, in the residual "
            "RMS the model leaves on the set",
            "separation_range_definition": "two standard deviations of what a recording is expected to show: the "
            "diagnosed model's parameters' covariance on the set (white noise, the "
            "restored levels and rounded starts) propagated to the step",
        },
        "notes": list(p.notes),
    }


def plan_lines(p: NextPlan) -> list[str]:
    """The lines ``steerid next-experiment`` prints for a load plan."""
    what, u = ("effort pulse(s)" if p.effort else "experiment(s)"), level_unit(p)
    lines = [
        f"next-experiment: {len(p.chosen)} {what}, {p.used_s:.3g} s of the {p.budget_s:g} s budget; "
        f"worst relative std {100 * p.criterion_now:.3g} % -> {100 * p.criterion_after:.3g} % (the stds the "
        "data give, fit-load's 'data' std: the motor constants' share is not lowered by more load experiments)"
    ]
    for k, a, b, v in zip(p.names, p.std_now, p.std_after, p.values):
        lines.append(f"  {k}: std {a:.3g} -> {b:.3g} ({100 * a / abs(v):.3g} % -> {100 * b / abs(v):.3g} % of {v:.4g})")
    for k, a, b, v in zip(p.effect_names, p.effect_std_now, p.effect_std_after, p.effect_values):
        rel = f" ({100 * a / abs(v):.3g} % -> {100 * b / abs(v):.3g} % of {v:.4g})" if v else ""
        lines.append(f"  {k}: std {a:.3g} -> {b:.3g}{rel} (as diagnose fits it)")
    kinds = {}
    for c in p.chosen:
        if c.kind == "loaded-breakaway":
            lines.append(
                f"  record a slow ramp from rest at {c.start_rad:.4g} rad: {c.ramp_V_per_s:g} V/s for "
                f"{c.duration_s:g} s ({c.purpose})"
            )
        elif c.sweep is not None:
            lines.append(
                f"  record a square sweep of +-{c.voltage_V:g} {u}, {c.sweep[0]:g} to {c.sweep[1]:g} Hz over "
                f"{c.hold_s:g} s, from {c.start_rad:.4g} rad ({c.purpose})"
            )
        elif c.kind == "closed-loop":
            lines.append(
                f"  record a closed-loop move of +-{c.voltage_V:g} about {c.start_rad:.4g} {_pos(p)}, each "
                f"held {c.hold_s:g} s (the set's controller; {c.purpose})"
            )
        else:
            kinds[(c.voltage_V, c.hold_s)] = kinds.get((c.voltage_V, c.hold_s), 0) + 1
    for (v, h), n in kinds.items():
        lines.append(f"  record {n} x: {v:g} {u} for {h:g} s, then {-v:g} {u} for {h:g} s (rests between)")
    for pr in p.pairs:
        lines.append(
            f"  {pr.causes[0]} vs {pr.causes[1]}: "
            + (
                f"separation {pr.separation_now:.2g} -> {pr.separation_after:.3g} noise floors (a recording: "
                f"{pr.separation_range[0]:.2g}-{pr.separation_range[1]:.3g})"
                if pr.separable
                else f"not separable: {pr.reason}"
            )
        )
    return lines


def _chosen_values(p, kind: str) -> list:
    """Every value (volts, kg) of a motor plan's chosen additions of ``kind``, in the order chosen."""
    return [v for c in p.chosen if c.kind == kind for v in c.values]


def _at_voltages(kind: str, exp_id: str, volts: list, what: str) -> dict:
    """A plan's experiment of steady readings at the voltages ``volts`` (``what``: its notes after the count)."""
    return {"kind": kind, "id": exp_id, "voltages_V": [float(v) for v in volts], "notes": f"{len(volts)} {what}"}


def motor_plan_doc(p, set_name: str) -> dict:
    """next-plan.yaml of a motor plan (:mod:`.motor`): one speed-vs-voltage experiment with every point
    chosen, one torque-arm experiment with every weight chosen, one generator entry per run and one motor-step
    entry per voltage (its steps as trials)."""
    from .motor import STEP_AT_S  # (the load's plans do not import the motor's fits)

    volts = _chosen_values(p, "speed-vs-voltage")
    masses = _chosen_values(p, "torque-arm")
    exps = []
    if volts:
        what = "steady-speed readings at the drive's upper voltages, both ways"
        exps.append(_at_voltages("speed-vs-voltage", "next-speed", volts, what))
    currents = _chosen_values(p, "no-load-current")
    if currents:
        what = "steady speeds with the current the free shaft draws at each (b directly)"
        exps.append(_at_voltages("no-load-current", "next-no-load", currents, what))
    if masses:
        exps.append(
            {
                "kind": "torque-arm",
                "id": "next-arm",
                "arm_length_m": p.arm_length_m,
                "masses_kg": [float(v) for v in masses],
                "notes": f"{len(masses)} more readings with the heaviest weight of the set's arm",
            }
        )
    for i, c in enumerate(c for c in p.chosen if c.kind == "generator"):
        exps.append(
            {
                "kind": "generator",
                "id": f"next-generator-{i + 1}",
                "duration_s": float(c.values[0]),
                "peak_speed_rad_per_s": float(c.values[1]),
                "notes": "the shaft turned by hand as in the set's most informative generator run, terminals "
                "open: both ways, up to the peak speed",
            }
        )
    counts: dict[float, int] = {}
    for c in p.chosen:
        if c.kind == "motor-step":
            counts[c.values[0]] = counts.get(c.values[0], 0) + 1
    for V, n in sorted(counts.items()):
        exps.append(
            {
                "kind": "motor-step",
                "id": f"next-step-{V:g}V".replace(".", "p"),
                "voltages_V": [float(V)],
                "trials": n,
                "step_at_s": STEP_AT_S,
                "duration_s": float(round(p.step_level_s + STEP_AT_S, 3)),
                "rate_hz": float(p.step_rate_hz),
                "notes": f"{n} voltage step(s) of {V:g} V from rest, each held {p.step_level_s:g} s as the "
                "set's steps are",
            }
        )
    params = {
        k: {
            "value": float(v),
            "unit": MOTOR_UNITS[k],
            "std_now": float(a),
            "std_after": float(b),
            "reduction_pct": float(100.0 * (1.0 - b / a)) if a > 0 else 0.0,
        }
        for k, v, a, b in zip(p.names, p.values, p.std_now, p.std_after)
    }
    return {
        "name": f"{set_name}-next",
        "seed": 1,
        "rig": dict(p.rig),
        "experiments": exps,
        "budget_s": p.budget_s,
        "used_s": p.used_s,
        "prediction": {
            "parameters": params,
            "criterion": f"the worst relative standard error of the motor's {', '.join(p.names)}, "
            "lowered greedily per second of rig time",
            "criterion_now": p.criterion_now,
            "criterion_after": p.criterion_after,
            "definition": "fit-motor's line fits (speed vs voltage for K, torque arm for kt, generator "
            "for kg): their information plus x x' / s^2 of each new point, s^2 the "
            "line's residual variance (a generator run: the set's most informative "
            "run's filtered samples over the samples per filter window); "
            "b = kt (1/K - kg)/R propagated as fit-motor does, and with no-load currents combined by "
            "inverse variance with kt times their line's slope (a line not yet begun: its readings "
            "scattered as the torque arm's currents); tau: the steps' "
            "sum of squares about their mean expected with the new steps (the set's "
            "tau values as they are, a new step's std from its Fisher information in "
            "the closed-form step model), over sqrt(steps (steps - 1)), at least the "
            "steps' own stds' root sum of squares over their number; "
            "Jm = tau kt/(R K)",
            "causes": [],
        },
        "notes": list(p.notes),
    }


def motor_plan_lines(p) -> list[str]:
    """The lines ``steerid next-experiment`` prints for a motor plan."""
    lines = [
        f"next-experiment (motor): {len(p.chosen)} addition(s), {p.used_s:.3g} s of the {p.budget_s:g} s "
        f"budget; worst relative std {100 * p.criterion_now:.3g} % -> {100 * p.criterion_after:.3g} %"
    ]
    for k, a, b, v in zip(p.names, p.std_now, p.std_after, p.values):
        lines.append(f"  {k}: std {a:.3g} -> {b:.3g} ({100 * a / abs(v):.3g} % -> {100 * b / abs(v):.3g} %)")
    volts = _chosen_values(p, "speed-vs-voltage")
    if volts:
        lines.append(f"  record steady speeds at {', '.join(f'{v:g}' for v in volts)} V")
    currents = _chosen_values(p, "no-load-current")
    if currents:
        lines.append(f"  record the no-load current at steady speeds at {', '.join(f'{v:g}' for v in currents)} V")
    n = len(_chosen_values(p, "torque-arm"))
    if n:
        lines.append(f"  record {n} more torque-arm readings at the heaviest weight")
    for c in (c for c in p.chosen if c.kind == "generator"):
        lines.append(f"  record a generator run of {c.values[0]:g} s, turned up to {c.values[1]:g} rad/s")
    steps = [c.values[0] for c in p.chosen if c.kind == "motor-step"]
    if steps:
        lines.append(
            f"  record voltage steps of {', '.join(f'{v:g}' for v in sorted(steps))} V, each held {p.step_level_s:g} s"
        )
    return lines
