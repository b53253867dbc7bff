# The shipped steering test-bench example; `make example` regenerates recordings/bench-example.
# A bench like the one of Haas et al. 2023 (not the same numbers): about 200 kg of moving mass,
# a fast force loop with a few ms of transport delay, a virtual spring of 400 N/mm.
name: steerid-example-hil-bench
seed: 20230901
bench:
  moving_mass_kg: 205.0
  loop_frequency_Hz: 90.0
  loop_damping: 0.7
  delay_ms: 3.0
  steering_stiffness_N_per_mm: 100.0      # the rack held by the steering in a feedback sweep
  steering_damping_N_s_per_mm: 4.2
  ratio_mm_per_rad: 8.3
  gimbal_error: 0.035                     # universal joints: +-3.5 % twice per revolution
  gimbal_phase_deg: 10.0
noise:
  force_N: 2.0          # load cell
  rack_mm: 0.0005       # rack position sensor
  angle_deg: 0.002      # steering-angle encoder
experiments:
  - {kind: ratio-sweep, id: ratio, lock_deg: 540, duration_s: 60, rate_hz: 50}
  # guidance sweeps, 0.1 -> 5 Hz in 30 s, +-20 deg at the wheel, logged at 400 Hz
  - {kind: guidance-sweep, id: uncompensated, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 0, delay_ms: 0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-160, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 160, delay_ms: 0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-185, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 185, delay_ms: 0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-210, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 210, delay_ms: 0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-235, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 235, delay_ms: 0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-210-dc-5.0, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 210, delay_ms: 5.0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-210-dc-6.5, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 210, delay_ms: 6.5}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-210-dc-8.0, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 210, delay_ms: 8.0}, duration_s: 30, rate_hz: 400}
  - {kind: guidance-sweep, id: ic-210-dc-9.5, virtual_stiffness_N_per_mm: 400, compensation: {inertia_mass_kg: 210, delay_ms: 9.5}, duration_s: 30, rate_hz: 400}
  # feedback sweeps: 500 N about a 100 N offset, without and with peak value control
  - {kind: feedback-sweep, id: feedback, amplitude_N: 500, offset_N: 100, duration_s: 30, rate_hz: 400}
  - {kind: feedback-sweep, id: feedback-pvc, amplitude_N: 500, offset_N: 100, duration_s: 30, rate_hz: 400, pvc: true}
