# simulated by steerid 0.1.0 from bench-plan.yaml
format: steerid/1
name: steerid-example-hil-bench
rig: {}
experiments:
- file: bench/ratio.csv
  kind: ratio-sweep
  id: ratio
- file: bench/uncompensated.csv
  kind: guidance-sweep
  id: uncompensated
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 0.0
    delay_ms: 0.0
- file: bench/ic-160.csv
  kind: guidance-sweep
  id: ic-160
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 160.0
    delay_ms: 0.0
- file: bench/ic-185.csv
  kind: guidance-sweep
  id: ic-185
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 185.0
    delay_ms: 0.0
- file: bench/ic-210.csv
  kind: guidance-sweep
  id: ic-210
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 210.0
    delay_ms: 0.0
- file: bench/ic-235.csv
  kind: guidance-sweep
  id: ic-235
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 235.0
    delay_ms: 0.0
- file: bench/ic-210-dc-5.0.csv
  kind: guidance-sweep
  id: ic-210-dc-5.0
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 210.0
    delay_ms: 5.0
- file: bench/ic-210-dc-6.5.csv
  kind: guidance-sweep
  id: ic-210-dc-6.5
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 210.0
    delay_ms: 6.5
- file: bench/ic-210-dc-8.0.csv
  kind: guidance-sweep
  id: ic-210-dc-8.0
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 210.0
    delay_ms: 8.0
- file: bench/ic-210-dc-9.5.csv
  kind: guidance-sweep
  id: ic-210-dc-9.5
  virtual_stiffness_N_per_mm: 400.0
  compensation:
    inertia_mass_kg: 210.0
    delay_ms: 9.5
- file: bench/feedback.csv
  kind: feedback-sweep
  id: feedback
  amplitude_N: 500.0
  offset_N: 100.0
- file: bench/feedback-pvc.csv
  kind: feedback-sweep
  id: feedback-pvc
  amplitude_N: 500.0
  offset_N: 100.0
  pvc:
    'on': true
    threshold_N: 25.0
