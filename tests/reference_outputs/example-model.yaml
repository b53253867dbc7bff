# steerid 0.1.0 fit-load recordings/example/manifest.yaml --motor tests/reference_outputs/example-motor.yaml
motor:
  K:
    value: 14.9796
    unit: rad_per_s_per_V
    std: 0.0178991
  kg:
    value: 0.0600023
    unit: V_s_per_rad
    std: 2.79051e-06
  kt:
    value: 0.0600246
    unit: N_m_per_A
    std: 7.53639e-05
  b:
    value: 0.000202744
    unit: N_m_s_per_rad
    std: 2.409e-06
  Tcf:
    value: 0.0199806
    unit: N_m
    std: 4.67701e-05
  tau:
    value: 0.0299998
    unit: s
    std: 1.47109e-06
  Jm:
    value: 6.01061e-05
    unit: kg_m2
    std: 1.04221e-07
  R:
    value: 2.0
    unit: ohm
gear_ratio: 5.0
load:
  J:
    value: 0.0499703
    unit: kg_m2
    std: 6.55194e-05
    std_data: 1.04556e-05
    std_jackknife: 1.2066e-05
  b:
    value: 0.0498805
    unit: N_m_s_per_rad
    std: 0.000105849
    std_data: 5.30451e-05
    std_jackknife: 6.86971e-05
  Tc:
    value: 0.400569
    unit: N_m
    std: 0.0006976
    std_data: 0.00019265
    std_jackknife: 0.000231823
  side: steering column
extensions:
- name: current-limit
  parameters:
    current_limit: 4.99634
shaft:
  J:
    value: 0.00205892
    unit: kg_m2
  b:
    value: 0.00219797
    unit: N_m_s_per_rad
  Tc:
    value: 0.100094
    unit: N_m
fit:
  method: 'output error: simulated position against the encoder, bounded least squares, each experiment
    simulated whole from its logged start'
  start:
    J:
      value: 0.0508495
      unit: kg_m2
      std: 6.67998e-05
    b:
      value: 0.049315
      unit: N_m_s_per_rad
      std: 0.000341328
    Tc:
      value: 0.400744
      unit: N_m
      std: 0.00126751
  start_method: IDIM-LS (inverse dynamics, zero-phase filtered states)
  tc_start_from: loaded-breakaway
  correlations:
    J-b: 0.639525
    J-Tc: 0.872987
    b-Tc: 0.472287
  experiments:
  - id: ol-04V
    kind: open-loop-step
    role: fit
    samples: 1041
    fit_pct: 99.7708
    rms_position: 0.00646136
    speed_fit_pct: 99.5196
    free_run:
      position_fit_pct: 99.771
      speed_fit_pct: 99.5196
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
      - t_from: 1.535
        t_to: 2.195
        measured: 4.78788
        predicted: 4.78859
      - t_from: 2.535
        t_to: 2.695
        measured: 0.0
        predicted: 0.0
      - t_from: 4.035
        t_to: 4.695
        measured: -4.7902
        predicted: -4.77973
      - t_from: 5.04
        t_to: 5.2
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.5219
    heldout_rms_position: 0.0134777
    input_outliers:
      count: 0
  - id: ol-06V
    kind: open-loop-step
    role: fit
    samples: 841
    fit_pct: 99.8994
    rms_position: 0.00842192
    speed_fit_pct: 99.8192
    free_run:
      position_fit_pct: 99.8995
      speed_fit_pct: 99.8192
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
      - t_from: 1.2
        t_to: 1.695
        measured: 18.1568
        predicted: 18.1517
      - t_from: 2.035
        t_to: 2.195
        measured: 0.0
        predicted: 0.0
      - t_from: 3.2
        t_to: 3.695
        measured: -18.1568
        predicted: -18.1612
      - t_from: 4.04
        t_to: 4.2
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8764
    heldout_rms_position: 0.0103467
    input_outliers:
      count: 0
  - id: ol-09V
    kind: open-loop-step
    role: fit
    samples: 601
    fit_pct: 99.8498
    rms_position: 0.0151028
    speed_fit_pct: 99.8101
    free_run:
      position_fit_pct: 99.85
      speed_fit_pct: 99.8101
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8086
    heldout_rms_position: 0.0192528
    input_outliers:
      count: 0
  - id: ol-12V
    kind: open-loop-step
    role: fit
    samples: 521
    fit_pct: 99.9784
    rms_position: 0.00231764
    speed_fit_pct: 99.8014
    free_run:
      position_fit_pct: 99.9785
      speed_fit_pct: 99.8014
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.9711
    heldout_rms_position: 0.00310514
    input_outliers:
      count: 0
  - id: ol-16V
    kind: open-loop-step
    role: fit
    samples: 461
    fit_pct: 99.8993
    rms_position: 0.00787396
    speed_fit_pct: 99.7678
    free_run:
      position_fit_pct: 99.8995
      speed_fit_pct: 99.7678
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8837
    heldout_rms_position: 0.009094
    input_outliers:
      count: 0
  - id: ol-20V
    kind: open-loop-step
    role: fit
    samples: 421
    fit_pct: 99.8661
    rms_position: 0.00782085
    speed_fit_pct: 99.6996
    free_run:
      position_fit_pct: 99.8664
      speed_fit_pct: 99.6996
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8578
    heldout_rms_position: 0.00830852
    input_outliers:
      count: 0
  - id: ol-mixed
    kind: open-loop-step
    role: fit
    samples: 721
    fit_pct: 99.9492
    rms_position: 0.00329131
    speed_fit_pct: 99.6554
    free_run:
      position_fit_pct: 99.9493
      speed_fit_pct: 99.6554
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
      - t_from: 1.47
        t_to: 1.795
        measured: -3.5494
        predicted: -3.5576
    heldout_fit_pct: 99.9473
    heldout_rms_position: 0.00341807
    input_outliers:
      count: 0
  - id: closed-loop
    kind: closed-loop
    role: validation
    samples: 3201
    fit_pct: 99.9663
    rms_position: 0.00727784
    speed_fit_pct: 99.862
    free_run:
      position_fit_pct: 99.9084
      speed_fit_pct: 99.8735
      judged_on: position
      initial_speed: 0.0
      steady_speeds: []
    input_outliers:
      count: 0
  holdout:
    method: leave-one-experiment-out
    median_fit_pct: 99.8764
  figures: 'free_run: simulated from each experiment''s start, only the initial speed estimated, never
    restarted (MATLAB compare); fit_pct: the fit''s own position fit'
  free_run:
    median_fit_pct: 99.8995
    median_position_fit_pct: 99.8995
    median_speed_fit_pct: 99.7846
  adequacy:
    adequate: true
    remaining:
      value: 0.0112453
      unit: rad
      share_of_range: 0.000151413
      floors: 1.20845
      signal: position
      measure: held-out position RMS
    judged_on:
      signal: position
      floor: sensor noise
      floor_value: 0.0093056
      sensor_floor: 0.0093056
      repeatability_floor: 0.0
      method: free run
      rule: held-out error within 3 floors and every experiment's free-run (or k-step) fit at least what
        its replicates reach, or what its floor leaves
      experiments:
      - id: ol-04V
        method: free run
        signal: position
        fit_pct: 99.771
        reach_pct: 98.604
        reach_from: noise floor
        ok: true
      - id: ol-06V
        method: free run
        signal: position
        fit_pct: 99.8995
        reach_pct: 99.6336
        reach_from: noise floor
        ok: true
      - id: ol-09V
        method: free run
        signal: position
        fit_pct: 99.85
        reach_pct: 99.7292
        reach_from: noise floor
        ok: true
      - id: ol-12V
        method: free run
        signal: position
        fit_pct: 99.9785
        reach_pct: 99.7666
        reach_from: noise floor
        ok: true
      - id: ol-16V
        method: free run
        signal: position
        fit_pct: 99.8995
        reach_pct: 99.8757
        reach_from: noise floor
        ok: true
      - id: ol-20V
        method: free run
        signal: position
        fit_pct: 99.8664
        reach_pct: 99.8306
        reach_from: noise floor
        ok: true
      - id: ol-mixed
        method: free run
        signal: position
        fit_pct: 99.9493
        reach_pct: 99.5733
        reach_from: noise floor
        ok: true
      - id: closed-loop
        method: free run
        signal: position
        fit_pct: 99.9084
        reach_pct: 99.7457
        reach_from: noise floor
        ok: true
  refinement:
    rule: the answer best on the free run of held-out experiments that also settles closer to the rig's
      steady speeds; the first unless another beats it on both
    kept: output error
    answers:
    - name: output error
      parameters:
        J: 0.0499703
        b: 0.0498805
        Tc: 0.400569
      heldout_free_run_pct: 99.8704
      free_run_pct: 99.8995
      steady_speed_error_pct: 0.0277803
      kept: true
    - name: IDIM-LS start
      parameters:
        J: 0.0508495
        b: 0.049315
        Tc: 0.402047
      heldout_free_run_pct: 98.5869
      free_run_pct: 98.6269
      steady_speed_error_pct: 1.21718
      kept: false
breakaway:
- id: loaded-breakaway
  Tc:
    value: 0.402047
    unit: N_m
    std: 0.000747132
  voltage_V: 3.34496
  fitted_Tc:
    value: 0.400569
    unit: N_m
    std: 0.0006976
warnings: []
notes: []
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
