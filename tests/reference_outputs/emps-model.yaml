# steerid 0.1.0 fit-load recordings/emps/manifest.yaml
gear_ratio: 1.0
axis: linear
load:
  J:
    value: 94.6813
    unit: kg
    std: 0.146573
    std_data: 0.146573
  b:
    value: 208.727
    unit: N_s_per_m
    std: 0.793595
    std_data: 0.793595
  Tc:
    value: 20.2537
    unit: N
    std: 0.0756632
    std_data: 0.0756632
  side: totals seen by the effort
extensions: []
fit:
  method: 'output error: simulated position against the encoder, bounded least squares, multiple shooting'
  start:
    J:
      value: 95.8253
      unit: kg
      std: 0.0625392
    b:
      value: 202.516
      unit: N_s_per_m
      std: 0.666452
    Tc:
      value: 20.4878
      unit: N
      std: 0.0592461
  start_method: IDIM-LS (inverse dynamics, zero-phase filtered states)
  tc_start_from: IDIM-LS
  correlations:
    J-b: 0.211876
    J-Tc: -0.300198
    b-Tc: -0.943308
  experiments:
  - id: estimation
    kind: effort-log
    role: fit
    samples: 24841
    fit_pct: 99.1215
    rms_position: 0.0007262
    speed_fit_pct: 92.1611
    heldout_fit_pct: 99.1227
    heldout_rms_position: 0.000725184
  - id: validation-pulses
    kind: effort-log
    role: held-out
    samples: 24841
    fit_pct: 99.0653
    rms_position: 0.000772637
    speed_fit_pct: 91.6843
  holdout:
    method: 'one experiment: fit on one half of its windows, predict the other'
    median_fit_pct: 99.094
  window_s: 0.189269
warnings: []
notes: []
source:
  set: emps-janot-gautier-brunot-2019
  manifest: recordings/emps/manifest.yaml
