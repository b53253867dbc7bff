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
    value: 0.0300016
    unit: s
    std: 2.06189e-06
  Jm:
    value: 6.01097e-05
    unit: kg_m2
    std: 1.04268e-07
  R:
    value: 2.0
    unit: ohm
gear_ratio: 5.0
load:
  J:
    value: 0.0499731
    unit: kg_m2
    std: 6.46982e-05
    std_data: 1.38607e-06
    std_jackknife: 1.14893e-05
  b:
    value: 0.049883
    unit: N_m_s_per_rad
    std: 9.16328e-05
    std_data: 2.43491e-06
    std_jackknife: 6.83676e-05
  Tc:
    value: 0.400565
    unit: N_m
    std: 0.000670492
    std_data: 5.83307e-06
    std_jackknife: 0.000234779
  side: steering column
extensions:
- name: current-limit
  parameters:
    current_limit: 4.99663
shaft:
  J:
    value: 0.00205903
    unit: kg_m2
  b:
    value: 0.00219807
    unit: N_m_s_per_rad
  Tc:
    value: 0.100094
    unit: N_m
fit:
  method: 'output error: simulated position against the encoder, bounded least squares, each experiment
    simulated whole from its logged start'
  start:
    J:
      value: 0.0508511
      unit: kg_m2
      std: 6.67988e-05
    b:
      value: 0.0493182
      unit: N_m_s_per_rad
      std: 0.000341323
    Tc:
      value: 0.400749
      unit: N_m
      std: 0.00126749
  start_method: IDIM-LS (inverse dynamics, zero-phase filtered states)
  tc_start_from: loaded-breakaway
  correlations:
    J-b: 0.751827
    J-Tc: 0.93618
    b-Tc: 0.705487
  experiments:
  - id: ol-04V
    kind: open-loop-step
    role: fit
    samples: 1041
    fit_pct: 99.7703
    rms_position: 0.0064748
    speed_fit_pct: 99.5198
    free_run:
      position_fit_pct: 99.7705
      speed_fit_pct: 99.5198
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
        predicted: 4.78863
      - t_from: 2.535
        t_to: 2.695
        measured: 0.0
        predicted: 0.0
      - t_from: 4.035
        t_to: 4.695
        measured: -4.7902
        predicted: -4.77977
      - t_from: 5.04
        t_to: 5.2
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.5167
    heldout_rms_position: 0.013624
  - id: ol-06V
    kind: open-loop-step
    role: fit
    samples: 841
    fit_pct: 99.8975
    rms_position: 0.00858174
    speed_fit_pct: 99.8194
    free_run:
      position_fit_pct: 99.8976
      speed_fit_pct: 99.8194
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
        predicted: 18.1513
      - t_from: 2.035
        t_to: 2.195
        measured: 0.0
        predicted: 0.0
      - t_from: 3.2
        t_to: 3.695
        measured: -18.1568
        predicted: -18.1608
      - t_from: 4.04
        t_to: 4.2
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.873
    heldout_rms_position: 0.0106361
  - id: ol-09V
    kind: open-loop-step
    role: fit
    samples: 601
    fit_pct: 99.8545
    rms_position: 0.0146348
    speed_fit_pct: 99.8115
    free_run:
      position_fit_pct: 99.8547
      speed_fit_pct: 99.8115
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8144
    heldout_rms_position: 0.0186641
  - id: ol-12V
    kind: open-loop-step
    role: fit
    samples: 521
    fit_pct: 99.983
    rms_position: 0.00183205
    speed_fit_pct: 99.8017
    free_run:
      position_fit_pct: 99.983
      speed_fit_pct: 99.8017
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.9784
    heldout_rms_position: 0.00232606
  - id: ol-16V
    kind: open-loop-step
    role: fit
    samples: 461
    fit_pct: 99.9092
    rms_position: 0.0070986
    speed_fit_pct: 99.7694
    free_run:
      position_fit_pct: 99.9094
      speed_fit_pct: 99.7694
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8952
    heldout_rms_position: 0.00819577
  - id: ol-20V
    kind: open-loop-step
    role: fit
    samples: 421
    fit_pct: 99.8762
    rms_position: 0.00723339
    speed_fit_pct: 99.7011
    free_run:
      position_fit_pct: 99.8764
      speed_fit_pct: 99.7011
      judged_on: position
      initial_speed: 0.0
      steady_speeds:
      - t_from: 0.135
        t_to: 0.195
        measured: 0.0
        predicted: 0.0
    heldout_fit_pct: 99.8686
    heldout_rms_position: 0.00767805
  - id: ol-mixed
    kind: open-loop-step
    role: fit
    samples: 721
    fit_pct: 99.9553
    rms_position: 0.0028972
    speed_fit_pct: 99.6562
    free_run:
      position_fit_pct: 99.9554
      speed_fit_pct: 99.6562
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
        predicted: -3.55758
    heldout_fit_pct: 99.9543
    heldout_rms_position: 0.0029645
  - id: closed-loop
    kind: closed-loop
    role: validation
    samples: 3201
    fit_pct: 99.9698
    rms_position: 0.00652558
    speed_fit_pct: 99.8667
    free_run:
      position_fit_pct: 99.9123
      speed_fit_pct: 99.8751
      judged_on: position
      initial_speed: 0.0
      steady_speeds: []
  holdout:
    method: leave-one-experiment-out
    median_fit_pct: 99.873
  figures: 'free_run: simulated from each experiment''s start, only the initial speed estimated, never
    restarted (MATLAB compare); fit_pct: the fit''s own position fit'
  free_run:
    median_fit_pct: 99.9035
    median_position_fit_pct: 99.9035
    median_speed_fit_pct: 99.7856
  refinement:
    rule: the answer best on the free run of held-out experiments that also settles closer to the rig's
      steady speeds; the first unless another beats it on both
    kept: output error
    answers:
    - name: output error
      parameters:
        J: 0.0499731
        b: 0.049883
        Tc: 0.400565
      heldout_free_run_pct: 99.8671
      free_run_pct: 99.8976
      steady_speed_error_pct: 0.0300527
      kept: true
    - name: IDIM-LS start
      parameters:
        J: 0.0508511
        b: 0.0493182
        Tc: 0.402047
      heldout_free_run_pct: 98.5959
      free_run_pct: 98.6245
      steady_speed_error_pct: 1.22037
      kept: false
breakaway:
- id: loaded-breakaway
  Tc:
    value: 0.402047
    unit: N_m
    std: 0.000747132
  voltage_V: 3.34496
  fitted_Tc:
    value: 0.400565
    unit: N_m
    std: 0.000670492
warnings: []
notes: []
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
