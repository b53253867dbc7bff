"""motor.yaml: the motor constants (the keys scripts read, docs/cli.md) with the details a reviewer wants."""

from __future__ import annotations

from .fit import MotorFit, current_line
from ..core.recording import RecordingSet
from ..io.models import motor_doc
from ..io.yamlio import figure


def motor_yaml(res: MotorFit, rset: RecordingSet) -> dict:
    """motor.yaml's document from a motor fit: the constants with std, the drive, the checks and evidence."""
    doc: dict = {"motor": motor_doc(res.motor, res.std)}
    doc["motor"]["tau"]["spread"] = res.tau_spread
    doc["motor"]["tau"]["trials"] = res.tau_trials
    if res.b_upper is not None:
        doc["motor"]["b"]["upper_bound"] = res.b_upper
    drive: dict = {"delay": figure(res.delay, "s", res.delay_std), "delay_modelled": res.delay_modelled}
    if res.current_limit is not None:
        drive["current_limit"] = figure(res.current_limit, "A", res.current_limit_std)
    if res.inductance is not None:
        drive["inductance"] = figure(res.inductance, "H", res.inductance_std)
    doc["drive"] = drive
    # the drive effects as model extensions, so that model files built on motor.yaml carry them
    ext = []
    if res.current_limit is not None:
        ext.append({"name": "current-limit", "parameters": {"current_limit": res.current_limit}})
    if res.inductance is not None:
        ext.append({"name": "inductance", "parameters": {"inductance": res.inductance}})
    if res.delay_modelled:
        ext.append({"name": "dead-time", "parameters": {"delay": res.delay}})
    doc["extensions"] = ext
    step_fits = res.steps
    if step_fits is not None:
        doc["steps"] = [
            {
                "id": s.id,
                "voltage_V": s.V,
                "tau_s": float(step_fits.tau[i]),
                "tau_std_s": float(step_fits.tau_std[i]),
                "steady_speed_rad_per_s": float(step_fits.wss[i]),
                "delay_s": float(step_fits.delay[i]),
                "determines_tau": s.id in res.tau_steps,
                "current_limited": bool(step_fits.limited[i]),
                "rms_position_error_rad": float(step_fits.rms[i]),
            }
            for i, s in enumerate(step_fits.steps)
        ]
        if res.excluded_steps:
            doc["steps_excluded"] = list(res.excluded_steps)
    ev: dict = {}
    if res.speed is not None:
        ev["speed_line_V0"] = figure(res.V0, "V")
    if res.Tcf_arm is not None:
        ev["torque_arm_intercept"] = figure(res.Tcf_arm, "N_m", res.Tcf_arm_std)
    if res.breakaways:
        ev["breakaway_current"] = [{"id": b.id, **figure(b.i_break, "A", b.i_break_std)} for b in res.breakaways]
    if res.no_load is not None:
        b, sb, tcf, stcf = current_line(res.motor.kt, res.std["kt"], res.no_load)
        ev["no_load_current"] = {
            "b": figure(b, "N_m_s_per_rad", sb),
            "Tcf": figure(tcf, "N_m", stcf),
            "points": int(res.no_load.used.sum()),
        }
    if res.generator is not None:
        ev["generator_offset"] = figure(res.generator.result.x[1], "V", res.generator.result.std[1])
    doc["evidence"] = ev
    doc["checks"] = [{"name": c.name, "passed": c.passed, "message": c.message} for c in res.checks]
    doc["warnings"] = list(res.warnings)
    doc["notes"] = list(res.notes)
    doc["source"] = {"set": rset.name, "manifest": str(rset.manifest)}
    return doc
