# Experiments of the shipped example set; `make example` regenerates recordings/example.
name: steerid-example-gcart-like
seed: 20050301
rig:
  encoder_counts_per_rev: 4096
  voltage_limit_V: 24.0
noise:
  voltage_V: 0.02        # std of the logged voltage
  current_A: 0.005       # std of the logged current
  speed_rel: 0.003       # relative std of a speed-vs-voltage reading
  speed_rpm: 1.0         # absolute std of that reading
experiments:
  # --- bare motor, shaft free ---
  - kind: speed-vs-voltage
    id: speed-sweep
    voltages_V: [0.5, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, -5, -10, -15, -20]
  - kind: generator
    id: generator
    duration_s: 8
    rate_hz: 1000
    peak_speed_rad_per_s: 250
  - kind: torque-arm
    id: torque-arm
    arm_length_m: 0.05
    masses_kg: [0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4, 0.45, 0.5]
  - {kind: breakaway, id: breakaway-1, ramp_A_per_s: 0.2, rate_hz: 1000}
  - {kind: breakaway, id: breakaway-2, ramp_A_per_s: 0.2, rate_hz: 1000}
  - {kind: breakaway, id: breakaway-3, ramp_A_per_s: 0.2, rate_hz: 1000}
  - kind: motor-step
    id: step
    voltages_V: [2, 4, 6, 8, 10, 12, 14, 16, 18, 20]
    trials: 2
    step_at_s: 0.05
    duration_s: 0.4
    rate_hz: 1000
  # --- motor driving the steering, 200 Hz logs ---
  - kind: open-loop-step
    id: ol-04V
    start_rad: -10
    sequence: [[0, 0.2], [4, 2.0], [0, 0.5], [-4, 2.0], [0, 0.5]]
  - kind: open-loop-step
    id: ol-06V
    start_rad: -15
    sequence: [[0, 0.2], [6, 1.5], [0, 0.5], [-6, 1.5], [0, 0.5]]
  - kind: open-loop-step
    id: ol-09V
    start_rad: -20
    sequence: [[0, 0.2], [9, 0.9], [0, 0.5], [-9, 0.9], [0, 0.5]]
  - kind: open-loop-step
    id: ol-12V
    start_rad: -25
    sequence: [[0, 0.2], [12, 0.7], [0, 0.5], [-12, 0.7], [0, 0.5]]
  - kind: open-loop-step
    id: ol-16V
    start_rad: -25
    sequence: [[0, 0.2], [16, 0.55], [0, 0.5], [-16, 0.55], [0, 0.5]]
  - kind: open-loop-step
    id: ol-20V
    start_rad: -25
    sequence: [[0, 0.2], [20, 0.45], [0, 0.5], [-20, 0.45], [0, 0.5]]
  - kind: open-loop-step
    id: ol-mixed
    start_rad: 5
    sequence: [[0, 0.2], [8, 0.6], [-4, 1.0], [10, 0.5], [0, 0.4], [-14, 0.5], [0, 0.4]]
  - kind: loaded-breakaway
    id: loaded-breakaway
    ramp_V_per_s: 1.0
  # --- position loop with the original controller ---
  - kind: closed-loop
    id: closed-loop
    start_rad: 0
    duration_s: 16
    controller: {kp: 1.5, ki: 1.0, kd: 0.1, rate_hz: 20}
    targets: [[0, 0], [0.5, 30], [4.5, -30], [8.5, 10], [12.5, 0]]
