# `steerid batch recordings --config configs/batch.yaml`: the shipped recordings as a CI job.
# Paths are relative to this file.
options:
  diagnose: {max_effects: 1}
checks:
  fit-motor:                 # the example's motor against the model that generated it
    reference: example-model.yaml
    within_pct: {motor.kt: 2, motor.kg: 2, motor.Jm: 5, motor.b: 15, motor.Tcf: 10}
  fit-load:
    reference: example-model.yaml
    within_pct: {load.J: 3, load.b: 5, load.Tc: 5}
  diagnose:
    allowed_causes: [none]   # a new effect on a rig that was adequate fails the build
  tune-pid:
    min: {margins.phase_margin_deg: 45, margins.gain_margin_dB: 6}
    max: {metrics.rise_time_s: 1.5, metrics.overshoot_pct: 20, metrics.peak_voltage_V: 24, margins.peak_sensitivity: 2}
  calibrate-bench:
    min: {inertia_compensation.mass_kg: 190, delay_compensation.delay_ms: 5}
    max: {inertia_compensation.mass_kg: 215, delay_compensation.delay_ms: 9}
sets:
  emps:                      # real data: against the benchmark's published parameters
    options:
      fit-load: {holdout: [validation-pulses]}
    checks:
      fit-load:
        reference: emps-published.yaml
        within_pct: {load.J: 3, load.b: 5, load.Tc: 5}
        accept_no_answer: true   # the base model's free run is below 0 % on both logs: the known answer
      diagnose:
        allowed_causes: [asymmetric-viscous, constant-load, asymmetric-friction]   # friction per direction (the authors)
        accept_no_answer: true   # a real rig: partly explained, what remains is beyond the encoder's floor
