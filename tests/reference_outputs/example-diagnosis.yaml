# steerid 0.1.0 diagnose recordings/example/manifest.yaml --model tests/reference_outputs/example-model.yaml
diagnosis:
  cause: none
  effects: []
  parameters: {}
  gain:
    before: 0.00845979
    after: 0.00845979
    improvement_pct: 0.0
    unit: rad
    measure: held-out position RMS (4-fold leave-experiments-out)
  candidates:
  - name: backlash
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -3278.68
      win_share: null
      rms_in_sample: 0.00308843
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      backlash: 0.00148834
    std:
      backlash: 0.000146802
    std_basis: white noise
  - name: gravity
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -791.224
      win_share: null
      rms_in_sample: 0.00462738
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      gravity_torque: 2.36357e-05
      zero_angle: -2.50598
    std:
      gravity_torque: 5.7e-07
      zero_angle: 0.0507926
    std_basis: white noise
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -29.0059
      win_share: null
      rms_in_sample: 0.00519174
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      viscous_pos: 0.00219925
      viscous_neg: 0.00219999
    std:
      viscous_pos: 7.05062e-08
      viscous_neg: 1.22182e-07
    std_basis: white noise
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -4.76652
      win_share: null
      rms_in_sample: 0.00521057
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      delay: 4.85065e-05
    std:
      delay: 8.37104e-06
    std_basis: white noise
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1.74803
      win_share: null
      rms_in_sample: 0.00521292
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      coulomb_pos: 0.100085
      coulomb_neg: 0.100081
    std:
      coulomb_pos: 7.57589e-07
      coulomb_neg: 1.03705e-06
    std_basis: white noise
  - name: constant-load
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1.74803
      win_share: null
      rms_in_sample: 0.00521292
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      load: 1.81681e-06
    std:
      load: 3.58399e-07
    std_basis: white noise
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 15.8108
      win_share: null
      rms_in_sample: 0.00522028
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      stiffness: 5.47015e-10
      center: -32.6413
    std:
      stiffness: 4.56353e-08
      center: 2576.73
    std_basis: white noise
  - name: inductance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 966.511
      win_share: null
      rms_in_sample: 0.0060242
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      inductance: 3.19397e-09
    std:
      inductance: 7.37821e-18
    std_basis: white noise
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 6568.89
      win_share: null
      rms_in_sample: 0.0138945
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      stiffness: 14.7432
      damping: 0.0360133
    std:
      stiffness: 0.200134
      damping: 0.00074212
    std_basis: white noise
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 22659.2
      win_share: null
      rms_in_sample: 0.153725
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      static_friction: 0.0789501
      stribeck_speed: 13.8739
    std:
      static_friction: 1.0961e-14
      stribeck_speed: 6.40066e-15
    std_basis: white noise
  - name: cogging
    status: 'not tried: no periodic structure in the base model''s residual (the speed residual by the
      angle modulo 2 pi / n, n = 1-36 per revolution); tried at the period its ripple hints at when nothing
      else explains the data'
  combinations: []
  verdict: 'the model is adequate: no extension beats it on held-out data beyond what noise explains;
    position 0.00846 rad held out (0.011 % of its range, 1.05 sensor noise floors of 0.0081), every experiment''s
    free run at what the rig allows; free run from each start (MATLAB compare) 99.9 %'
  adequate: true
  explained: fully
  remaining:
    value: 0.00845979
    unit: rad
    share_of_range: 0.000113907
    floors: 1.04721
    signal: position
    measure: held-out position RMS
  judged_on:
    signal: position
    floor: sensor noise
    floor_value: 0.00807839
    sensor_floor: 0.00807839
    repeatability_floor: 0.0
    method: free run
    rule: held-out error within 3 floors and every experiment's free-run (or k-step) fit at least what
      its replicates reach, or what its floor leaves
    experiments:
    - id: ol-04V
      method: free run
      signal: position
      fit_pct: 99.7596
      reach_pct: 98.6473
      reach_from: noise floor
      ok: true
    - id: ol-06V
      method: free run
      signal: position
      fit_pct: 99.8825
      reach_pct: 99.6222
      reach_from: noise floor
      ok: true
    - id: ol-09V
      method: free run
      signal: position
      fit_pct: 99.8885
      reach_pct: 99.7032
      reach_from: noise floor
      ok: true
    - id: ol-12V
      method: free run
      signal: position
      fit_pct: 99.976
      reach_pct: 99.7874
      reach_from: noise floor
      ok: true
    - id: ol-16V
      method: free run
      signal: position
      fit_pct: 99.9795
      reach_pct: 99.8908
      reach_from: noise floor
      ok: true
    - id: ol-20V
      method: free run
      signal: position
      fit_pct: 99.9471
      reach_pct: 99.8294
      reach_from: noise floor
      ok: true
    - id: ol-mixed
      method: free run
      signal: position
      fit_pct: 99.9317
      reach_pct: 99.521
      reach_from: noise floor
      ok: true
    - id: closed-loop
      method: free run
      signal: position
      fit_pct: 99.9334
      reach_pct: 99.7685
      reach_from: noise floor
      ok: true
  dropped: []
  ties: []
  found: []
  noise_floor: 0.00807839
  floor:
    value: 0.00808045
    judged_against: noise floor
  heldout_in_noise_floors: 1.04694
  unexplained_structure: []
  heldout:
  - id: ol-04V
    before: 0.0146849
    after: 0.0146849
  - id: ol-16V
    before: 0.00252546
    after: 0.00252546
  - id: loaded-breakaway
    before: 0.000763064
    after: 0.000763064
  - id: ol-06V
    before: 0.0135865
    after: 0.0135865
  - id: ol-20V
    before: 0.00355113
    after: 0.00355113
  - id: ol-09V
    before: 0.0186561
    after: 0.0186561
  - id: ol-mixed
    before: 0.00420819
    after: 0.00420819
  - id: ol-12V
    before: 0.0050332
    after: 0.0050332
  - id: closed-loop
    before: 0.000733117
    after: 0.000733117
  rounds:
  - base: base + current-limit
    heldout_before: 0.00845979
    winner: null
    ties: []
    candidates:
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -3278.68
        win_share: null
        rms_in_sample: 0.00308843
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        backlash: 0.00148834
      std:
        backlash: 0.000146802
      std_basis: white noise
    - name: gravity
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -791.224
        win_share: null
        rms_in_sample: 0.00462738
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        gravity_torque: 2.36357e-05
        zero_angle: -2.50598
      std:
        gravity_torque: 5.7e-07
        zero_angle: 0.0507926
      std_basis: white noise
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -29.0059
        win_share: null
        rms_in_sample: 0.00519174
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        viscous_pos: 0.00219925
        viscous_neg: 0.00219999
      std:
        viscous_pos: 7.05062e-08
        viscous_neg: 1.22182e-07
      std_basis: white noise
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -4.76652
        win_share: null
        rms_in_sample: 0.00521057
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        delay: 4.85065e-05
      std:
        delay: 8.37104e-06
      std_basis: white noise
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1.74803
        win_share: null
        rms_in_sample: 0.00521292
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        coulomb_pos: 0.100085
        coulomb_neg: 0.100081
      std:
        coulomb_pos: 7.57589e-07
        coulomb_neg: 1.03705e-06
      std_basis: white noise
    - name: constant-load
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1.74803
        win_share: null
        rms_in_sample: 0.00521292
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        load: 1.81681e-06
      std:
        load: 3.58399e-07
      std_basis: white noise
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 15.8108
        win_share: null
        rms_in_sample: 0.00522028
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        stiffness: 5.47015e-10
        center: -32.6413
      std:
        stiffness: 4.56353e-08
        center: 2576.73
      std_basis: white noise
    - name: inductance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 966.511
        win_share: null
        rms_in_sample: 0.0060242
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        inductance: 3.19397e-09
      std:
        inductance: 7.37821e-18
      std_basis: white noise
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 6568.89
        win_share: null
        rms_in_sample: 0.0138945
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        stiffness: 14.7432
        damping: 0.0360133
      std:
        stiffness: 0.200134
        damping: 0.00074212
      std_basis: white noise
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 22659.2
        win_share: null
        rms_in_sample: 0.153725
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        static_friction: 0.0789501
        stribeck_speed: 13.8739
      std:
        static_friction: 1.0961e-14
        stribeck_speed: 6.40066e-15
      std_basis: white noise
    - name: cogging
      status: 'not tried: no periodic structure in the base model''s residual (the speed residual by the
        angle modulo 2 pi / n, n = 1-36 per revolution); tried at the period its ripple hints at when
        nothing else explains the data'
  residuals:
    before:
      rms_position: 0.00653376
      rms_speed: 0.0368403
      effective_samples: 2122.81
      whiteness:
        white: false
        band_99pct: 0.0346785
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0920834
      conditions:
      - name: input level
        structured: false
        eta2: 0.000879226
        p: 0.62399
        bins:
        - label: low |input|
          mean_speed_residual: 0.00153689
          samples: 1503
        - label: mid |input|
          mean_speed_residual: -6.31813e-05
          samples: 822
        - label: high |input|
          mean_speed_residual: -7.60209e-05
          samples: 474
      - name: direction
        structured: false
        eta2: 0.000117351
        p: 0.680283
        bins:
        - label: negative
          mean_speed_residual: 0.000859961
          samples: 1807
        - label: positive
          mean_speed_residual: 3.49771e-05
          samples: 1969
      - name: direction reversal
        structured: false
        eta2: 0.000125951
        p: 0.973425
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.00117392
          samples: 93
        - label: 50-200 ms after
          mean_speed_residual: 0.00118172
          samples: 272
        - label: '> 200 ms after'
          mean_speed_residual: -0.000157773
          samples: 1619
        - label: no reversal yet
          mean_speed_residual: 0.000635813
          samples: 2680
      - name: speed near zero
        structured: false
        eta2: 2.06171e-06
        p: 0.951593
        bins:
        - label: near zero
          mean_speed_residual: 0.000288657
          samples: 888
        - label: moving
          mean_speed_residual: 0.000429772
          samples: 3776
      - name: position in the range
        structured: false
        eta2: 0.00126546
        p: 0.766508
        bins:
        - label: position 1/5
          mean_speed_residual: -0.00157009
          samples: 784
        - label: position 2/5
          mean_speed_residual: -1.82599e-06
          samples: 1385
        - label: position 3/5
          mean_speed_residual: 0.00184696
          samples: 944
        - label: position 4/5
          mean_speed_residual: 0.00231749
          samples: 455
        - label: position 5/5
          mean_speed_residual: 0.000280358
          samples: 208
      - name: time since a step
        structured: false
        eta2: 0.000480454
        p: 0.835278
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.00188936
          samples: 129
        - label: 20-100 ms
          mean_speed_residual: -0.000491833
          samples: 472
        - label: 0.1-0.5 s
          mean_speed_residual: -0.000377688
          samples: 1962
        - label: '> 0.5 s'
          mean_speed_residual: 0.00124159
          samples: 2101
      - name: position, periodic
        structured: false
        eta2: 0.00483545
        p: 0.181364
        bins:
        - label: 1/rev phase 1/6
          mean_speed_residual: 0.00146903
          samples: 812
        - label: 1/rev phase 2/6
          mean_speed_residual: 0.00257496
          samples: 786
        - label: 1/rev phase 3/6
          mean_speed_residual: 0.00236496
          samples: 766
        - label: 1/rev phase 4/6
          mean_speed_residual: -0.00293534
          samples: 648
        - label: 1/rev phase 5/6
          mean_speed_residual: 0.00111842
          samples: 512
        - label: 1/rev phase 6/6
          mean_speed_residual: -0.00458103
          samples: 552
      structured: []
    after: null
  free_run:
    before:
      median_fit_pct: 99.8996
      median_position_fit_pct: 99.8996
      median_speed_fit_pct: 99.7846
    after:
      median_fit_pct: 99.9326
      median_position_fit_pct: 99.9326
      median_speed_fit_pct: 99.7896
    experiments:
    - id: ol-04V
      kind: open-loop-step
      before:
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
      after:
        position_fit_pct: 99.7596
        speed_fit_pct: 99.5232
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
          predicted: 4.78949
        - t_from: 2.535
          t_to: 2.695
          measured: 0.0
          predicted: 0.0
        - t_from: 4.035
          t_to: 4.695
          measured: -4.7902
          predicted: -4.78064
        - t_from: 5.04
          t_to: 5.2
          measured: 0.0
          predicted: 0.0
    - id: ol-06V
      kind: open-loop-step
      before:
        position_fit_pct: 99.8996
        speed_fit_pct: 99.8191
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
      after:
        position_fit_pct: 99.8825
        speed_fit_pct: 99.8199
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
          predicted: 18.1484
        - t_from: 2.035
          t_to: 2.195
          measured: 0.0
          predicted: 0.0
        - t_from: 3.2
          t_to: 3.695
          measured: -18.1568
          predicted: -18.1579
        - t_from: 4.04
          t_to: 4.2
          measured: 0.0
          predicted: 0.0
    - id: ol-09V
      kind: open-loop-step
      before:
        position_fit_pct: 99.85
        speed_fit_pct: 99.8101
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
      after:
        position_fit_pct: 99.8885
        speed_fit_pct: 99.8207
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
    - id: ol-12V
      kind: open-loop-step
      before:
        position_fit_pct: 99.9785
        speed_fit_pct: 99.8014
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
      after:
        position_fit_pct: 99.976
        speed_fit_pct: 99.8026
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
    - id: ol-16V
      kind: open-loop-step
      before:
        position_fit_pct: 99.8996
        speed_fit_pct: 99.7678
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
      after:
        position_fit_pct: 99.9795
        speed_fit_pct: 99.7765
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
    - id: ol-20V
      kind: open-loop-step
      before:
        position_fit_pct: 99.8664
        speed_fit_pct: 99.6997
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
      after:
        position_fit_pct: 99.9471
        speed_fit_pct: 99.7079
        judged_on: position
        initial_speed: 0.0
        steady_speeds:
        - t_from: 0.135
          t_to: 0.195
          measured: 0.0
          predicted: 0.0
    - id: ol-mixed
      kind: open-loop-step
      before:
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
      after:
        position_fit_pct: 99.9317
        speed_fit_pct: 99.6599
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
          predicted: -3.55791
    - id: closed-loop
      kind: closed-loop
      before:
        position_fit_pct: 99.9085
        speed_fit_pct: 99.8735
        judged_on: position
        initial_speed: 0.0
        steady_speeds: []
      after:
        position_fit_pct: 99.9334
        speed_fit_pct: 99.8823
        judged_on: position
        initial_speed: 0.0
        steady_speeds: []
model:
  motor:
    K:
      value: 14.9796
      unit: rad_per_s_per_V
    kg:
      value: 0.0600023
      unit: V_s_per_rad
    kt:
      value: 0.0600246
      unit: N_m_per_A
    b:
      value: 0.000202744
      unit: N_m_s_per_rad
    Tcf:
      value: 0.0199806
      unit: N_m
    tau:
      value: 0.0299998
      unit: s
    Jm:
      value: 6.01061e-05
      unit: kg_m2
    R:
      value: 2.0
      unit: ohm
  gear_ratio: 5.0
  load:
    J:
      value: 0.0499933
      unit: kg_m2
    b:
      value: 0.0499056
      unit: N_m_s_per_rad
    Tc:
      value: 0.400522
      unit: N_m
  extensions:
  - name: current-limit
    parameters:
      current_limit: 4.99872
notes:
- the base model's held-out error (0.00846) is at the floor (0.00808)
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
