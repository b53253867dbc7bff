# steerid 0.1.0 fit-load recordings/emps/manifest.yaml
gear_ratio: 1.0
axis: linear
load:
  J:
    value: 95.1539
    unit: kg
    std: 0.115384
    std_data: 0.115384
  b:
    value: 211.831
    unit: N_s_per_m
    std: 0.564158
    std_data: 0.564158
  Tc:
    value: 20.6464
    unit: N
    std: 0.0527451
    std_data: 0.0527451
  side: totals seen by the effort
extensions: []
fit:
  method: 'output error: simulated position against the encoder, bounded least squares, multiple shooting'
  start:
    J:
      value: 96.1114
      unit: kg
      std: 0.0521343
    b:
      value: 205.88
      unit: N_s_per_m
      std: 0.583685
    Tc:
      value: 20.7262
      unit: N
      std: 0.0518889
  start_method: IDIM-LS (inverse dynamics, zero-phase filtered states)
  tc_start_from: IDIM-LS
  correlations:
    J-b: 0.215252
    J-Tc: -0.278569
    b-Tc: -0.942926
  experiments:
  - id: estimation
    kind: effort-log
    role: fit
    samples: 24841
    fit_pct: 99.1247
    rms_position: 0.000723559
    speed_fit_pct: 92.1261
    free_run:
      position_fit_pct: -93.0818
      speed_fit_pct: 84.9031
      judged_on: position
      initial_speed: 0.010277
      steady_speeds: []
    heldout_fit_pct: 99.095
    heldout_rms_position: 0.000748092
  - id: validation-pulses
    kind: effort-log
    role: fit
    samples: 24841
    fit_pct: 99.1181
    rms_position: 0.000728952
    speed_fit_pct: 92.0877
    free_run:
      position_fit_pct: -110.726
      speed_fit_pct: 84.0661
      judged_on: position
      initial_speed: 0.00932273
      steady_speeds: []
    heldout_fit_pct: 99.0873
    heldout_rms_position: 0.000754439
  holdout:
    method: leave-one-experiment-out
    median_fit_pct: 99.0911
  window_s: 0.186733
  figures: 'free_run: simulated from each experiment''s start, only the initial speed estimated, never
    restarted (MATLAB compare); fit_pct: the fit''s own windowed (multiple shooting) position fit'
  free_run:
    median_fit_pct: -101.904
    median_position_fit_pct: -101.904
    median_speed_fit_pct: 84.4846
  refinement:
    rule: the answer best on the free run of held-out experiments that also settles closer to the rig's
      steady speeds; the first unless another beats it on both
    kept: output error, windows
    answers:
    - name: output error, windows
      parameters:
        J: 95.1539
        b: 211.831
        Tc: 20.6464
      heldout_free_run_pct: -102.529
      free_run_pct: -101.904
      steady_speed_error_pct: null
      kept: true
    - name: output error, each experiment whole
      parameters:
        J: 196.371
        b: 598.201
        Tc: 7.37454e-36
      heldout_free_run_pct: -19.0407
      free_run_pct: -19.0459
      steady_speed_error_pct: null
      kept: false
    - name: IDIM-LS start
      parameters:
        J: 96.1114
        b: 205.88
        Tc: 20.7262
      heldout_free_run_pct: -108.445
      free_run_pct: -108.218
      steady_speed_error_pct: null
      kept: false
warnings:
- 'experiment ''estimation'': free-run position fit only -93.1 % (simulated from its start, never restarted);
  run steerid diagnose'
- 'experiment ''validation-pulses'': free-run position fit only -110.7 % (simulated from its start, never
  restarted); run steerid diagnose'
notes: []
source:
  set: emps-janot-gautier-brunot-2019
  manifest: recordings/emps/manifest.yaml
