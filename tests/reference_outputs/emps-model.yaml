# steerid 0.1.0 fit-load recordings/emps/manifest.yaml
gear_ratio: 1.0
axis: linear
load:
  J:
    value: 95.1539
    unit: kg
    std: 0.115489
    std_data: 0.115489
  b:
    value: 211.831
    unit: N_s_per_m
    std: 0.56826
    std_data: 0.56826
  Tc:
    value: 20.6464
    unit: N
    std: 0.0531191
    std_data: 0.0531191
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
    J-b: 0.216348
    J-Tc: -0.278981
    b-Tc: -0.943209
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
    input_outliers:
      count: 0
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
    input_outliers:
      count: 0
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
  adequacy:
    adequate: false
    remaining:
      value: 0.000751272
      unit: m
      share_of_range: 0.00304739
      floors: 505.76
      signal: position
      measure: held-out position RMS
    judged_on:
      signal: position
      floor: sensor noise
      floor_value: 1.48543e-06
      sensor_floor: 1.48543e-06
      repeatability_floor: 0.0
      method: free run
      rule: held-out error within 3 floors and every experiment's free-run (or k-step) fit at least what
        its replicates reach, or what its floor leaves
      experiments:
      - id: estimation
        method: free run
        signal: position
        fit_pct: -93.0818
        reach_pct: 98.8907
        reach_from: noise floor
        ok: false
      - id: validation-pulses
        method: free run
        signal: position
        fit_pct: -110.726
        reach_pct: 98.6094
        reach_from: noise floor
        ok: false
  no_answer:
  - every experiment's free-run fit is below 0 % (estimation -93.1 %, validation-pulses -110.7 %)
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
        J: 196.37
        b: 598.201
        Tc: 8.94184e-36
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
