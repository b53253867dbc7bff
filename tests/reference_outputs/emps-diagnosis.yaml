# steerid 0.1.0 diagnose recordings/emps/manifest.yaml --model tests/reference_outputs/emps-model.yaml
diagnosis:
  cause: asymmetric-viscous
  effects:
  - asymmetric-viscous
  parameters:
    viscous_pos: 158.884
    viscous_neg: 239.544
  gain:
    before: 0.000693901
    after: 0.00020977
    improvement_pct: 69.7695
    unit: m
    measure: held-out position RMS (2-fold leave-experiments-out)
  candidates:
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: 0.00020977
      improvement_pct: 69.7695
      delta_bic: -2349.25
      win_share: 0.873188
      rms_in_sample: 0.000130859
      explained_share: 0.908616
    qualifies: true
    parameters:
      viscous_pos: 158.884
      viscous_neg: 239.544
    std:
      viscous_pos: 0.129156
      viscous_neg: 0.139281
    std_basis: errors in variables
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: 0.000321765
      improvement_pct: 53.6295
      delta_bic: -1292.93
      win_share: 0.789855
      rms_in_sample: 0.000273154
      explained_share: 0.784982
    qualifies: true
    parameters:
      coulomb_pos: 18.0908
      coulomb_neg: 24.9499
    std:
      coulomb_pos: 0.0207982
      coulomb_neg: 0.0225137
    std_basis: white noise
  - name: constant-load
    status: fitted
    score:
      heldout_rms: 0.000321766
      improvement_pct: 53.6294
      delta_bic: -1292.93
      win_share: 0.789855
      rms_in_sample: 0.000273154
      explained_share: 0.78498
    qualifies: true
    parameters:
      load: -3.43078
    std:
      load: 0.0066242
    std_basis: white noise
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1068.35
      win_share: null
      rms_in_sample: 0.000317957
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 16.2911
      center: 0.30814
    std:
      stiffness: 0.129402
      center: 0.0016025
    std_basis: white noise
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 3.60376
      win_share: null
      rms_in_sample: 0.000667898
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 1447740.0
      damping: 225.045
      inertia_share: 0.420339
    std:
      stiffness: 17526.6
      damping: 31.0915
      inertia_share: 0.0193827
    std_basis: white noise
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 6.49547
      win_share: null
      rms_in_sample: 0.000675405
      explained_share: null
    qualifies: false
    parameters:
      delay: 0.000130009
    std:
      delay: 0.000139772
    std_basis: white noise
  - name: backlash
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 11.8474
      win_share: null
      rms_in_sample: 0.000668674
      explained_share: null
    qualifies: false
    parameters:
      backlash: 0.000272117
      inertia_share: 0.431176
    std:
      backlash: 1.40235e-05
      inertia_share: 0.0122711
    std_basis: white noise
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 13.0552
      win_share: null
      rms_in_sample: 0.000675398
      explained_share: null
    qualifies: false
    parameters:
      static_friction: 24.6669
      stribeck_speed: 0.00069105
    std:
      static_friction: 12.2516
      stribeck_speed: 0.00336742
    std_basis: white noise
  - name: cogging
    status: 'not tried: a linear axis logs metres: its detents'' period is the motor''s per revolution
      through the screw pitch, which the rig file does not give'
  - name: current-limit
    status: 'not tried: does not apply to a effort-driven rig'
  - name: gravity
    status: 'not tried: a linear axis has no angle for gravity to act on (a slope is a constant load)'
  - name: inductance
    status: 'not tried: does not apply to a effort-driven rig'
  combinations: []
  verdict: 'partly explained by asymmetric-viscous: held-out position RMS 0.000694 -> 0.00021 (69.8 %
    better), but the model is not adequate; what remains: position 0.00021 m held out (0.085 % of its
    range, 136 sensor noise floors of 1.5e-06); below what the rig allows: validation-pulses free run
    position 96.1 % (reach 98.8 %, noise floor), estimation free run position 97.0 % (reach 99.3 %, noise
    floor); the residual carries structure in position, periodic (eta2 0.10), position in the range (eta2
    0.07); free run from each start (MATLAB compare) -101.9 % -> 96.5 %'
  adequate: false
  explained: partly
  remaining:
    value: 0.00020977
    unit: m
    share_of_range: 0.00085089
    floors: 135.836
    signal: position
    measure: held-out position RMS
  judged_on:
    signal: position
    floor: sensor noise
    floor_value: 1.54429e-06
    sensor_floor: 1.54429e-06
    repeatability_floor: 0.0
    method: free run
    rule: held-out error within 3 floors and every experiment's free-run (or k-step) fit at least what
      its replicates reach, or what its floor leaves
    experiments:
    - id: estimation
      method: free run
      signal: position
      fit_pct: 97.0056
      reach_pct: 99.2572
      reach_from: noise floor
      ok: false
    - id: validation-pulses
      method: free run
      signal: position
      fit_pct: 96.0518
      reach_pct: 98.8152
      reach_from: noise floor
      ok: false
  dropped: []
  ties: []
  found:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 158.884
      viscous_neg: 239.544
  noise_floor: 1.54429e-06
  floor:
    value: 1.51498e-06
    judged_against: noise floor
  heldout_in_noise_floors: 138.464
  unexplained_structure:
  - condition: position, periodic
    eta2: 0.102745
  - condition: position in the range
    eta2: 0.0709418
  heldout:
  - id: estimation
    before: 0.000687011
    after: 0.000205858
  - id: validation-pulses
    before: 0.000700723
    after: 0.000213609
  rounds:
  - base: base model
    heldout_before: 0.000693901
    winner: asymmetric-viscous
    ties: []
    candidates:
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: 0.00020977
        improvement_pct: 69.7695
        delta_bic: -2349.25
        win_share: 0.873188
        rms_in_sample: 0.000130859
        explained_share: 0.908616
      qualifies: true
      parameters:
        viscous_pos: 158.884
        viscous_neg: 239.544
      std:
        viscous_pos: 0.129156
        viscous_neg: 0.139281
      std_basis: errors in variables
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: 0.000321765
        improvement_pct: 53.6295
        delta_bic: -1292.93
        win_share: 0.789855
        rms_in_sample: 0.000273154
        explained_share: 0.784982
      qualifies: true
      parameters:
        coulomb_pos: 18.0908
        coulomb_neg: 24.9499
      std:
        coulomb_pos: 0.0207982
        coulomb_neg: 0.0225137
      std_basis: white noise
    - name: constant-load
      status: fitted
      score:
        heldout_rms: 0.000321766
        improvement_pct: 53.6294
        delta_bic: -1292.93
        win_share: 0.789855
        rms_in_sample: 0.000273154
        explained_share: 0.78498
      qualifies: true
      parameters:
        load: -3.43078
      std:
        load: 0.0066242
      std_basis: white noise
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1068.35
        win_share: null
        rms_in_sample: 0.000317957
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 16.2911
        center: 0.30814
      std:
        stiffness: 0.129402
        center: 0.0016025
      std_basis: white noise
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 3.60376
        win_share: null
        rms_in_sample: 0.000667898
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 1447740.0
        damping: 225.045
        inertia_share: 0.420339
      std:
        stiffness: 17526.6
        damping: 31.0915
        inertia_share: 0.0193827
      std_basis: white noise
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 6.49547
        win_share: null
        rms_in_sample: 0.000675405
        explained_share: null
      qualifies: false
      parameters:
        delay: 0.000130009
      std:
        delay: 0.000139772
      std_basis: white noise
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 11.8474
        win_share: null
        rms_in_sample: 0.000668674
        explained_share: null
      qualifies: false
      parameters:
        backlash: 0.000272117
        inertia_share: 0.431176
      std:
        backlash: 1.40235e-05
        inertia_share: 0.0122711
      std_basis: white noise
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 13.0552
        win_share: null
        rms_in_sample: 0.000675398
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 24.6669
        stribeck_speed: 0.00069105
      std:
        static_friction: 12.2516
        stribeck_speed: 0.00336742
      std_basis: white noise
    - name: cogging
      status: 'not tried: a linear axis logs metres: its detents'' period is the motor''s per revolution
        through the screw pitch, which the rig file does not give'
    - name: current-limit
      status: 'not tried: does not apply to a effort-driven rig'
    - name: gravity
      status: 'not tried: a linear axis has no angle for gravity to act on (a slope is a constant load)'
    - name: inductance
      status: 'not tried: does not apply to a effort-driven rig'
  - base: base + asymmetric-viscous
    heldout_before: 0.000209617
    winner: null
    ties: []
    candidates:
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: 0.000205855
        improvement_pct: 1.79498
        delta_bic: -45.4551
        win_share: 0.561594
        rms_in_sample: 0.000125852
        explained_share: 0.0355793
      qualifies: false
      parameters:
        stiffness: 2.90869
        center: 0.185681
      std:
        stiffness: 0.0442403
        center: 0.00312251
      std_basis: white noise
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: 0.000209254
        improvement_pct: 0.173402
        delta_bic: -0.959476
        win_share: 0.528986
        rms_in_sample: 0.000130411
        explained_share: 0.00346521
      qualifies: false
      parameters:
        coulomb_pos: 21.3331
        coulomb_neg: 21.7376
      std:
        coulomb_pos: 0.0135956
        coulomb_neg: 0.014031
      std_basis: white noise
    - name: constant-load
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -0.95927
        win_share: null
        rms_in_sample: 0.000130411
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        load: -0.202348
      std:
        load: 0.00886749
      std_basis: white noise
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 6.57608
        win_share: null
        rms_in_sample: 0.000131097
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        delay: 8.5199e-10
      std:
        delay: 3.05959e-05
      std_basis: white noise
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 10.1502
        win_share: null
        rms_in_sample: 0.000130823
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 32.4335
        stribeck_speed: 0.000735527
      std:
        static_friction: 1.31014
        stribeck_speed: 0.000145256
      std_basis: white noise
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 19.1467
        win_share: null
        rms_in_sample: 0.000131044
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 84238400.0
        damping: 12067.9
        inertia_share: 0.128859
      std:
        stiffness: 77079700.0
        damping: 60030.2
        inertia_share: 0.158802
      std_basis: white noise
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 123.062
        win_share: null
        rms_in_sample: 0.000140239
        explained_share: null
      qualifies: false
      parameters:
        backlash: 6.63919e-05
        inertia_share: 0.304148
      std:
        backlash: 1.70488e-06
        inertia_share: 0.00959209
      std_basis: white noise
    - name: cogging
      status: 'not tried: a linear axis logs metres: its detents'' period is the motor''s per revolution
        through the screw pitch, which the rig file does not give'
    - name: current-limit
      status: 'not tried: does not apply to a effort-driven rig'
    - name: gravity
      status: 'not tried: a linear axis has no angle for gravity to act on (a slope is a constant load)'
    - name: inductance
      status: 'not tried: does not apply to a effort-driven rig'
  residuals:
    before:
      rms_position: 0.00067543
      rms_speed: 0.00674265
      effective_samples: 717.724
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0689494
      conditions:
      - name: input level
        structured: false
        eta2: 0.0121677
        p: 0.01532
        bins:
        - label: low |input|
          mean_speed_residual: 0.00323236
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.000604547
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.00225553
          samples: 56
      - name: direction
        structured: false
        eta2: 0.00338537
        p: 0.123986
        bins:
        - label: negative
          mean_speed_residual: 0.0026799
          samples: 24059
        - label: positive
          mean_speed_residual: 0.00338675
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.00977684
        p: 0.0706554
        bins:
        - label: < 50 ms after
          mean_speed_residual: -0.000205767
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: 0.00101683
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 0.00320227
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 0.00271675
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 0.00132297
        p: 0.330424
        bins:
        - label: near zero
          mean_speed_residual: 0.00162079
          samples: 1228
        - label: moving
          mean_speed_residual: 0.00303493
          samples: 48338
      - name: position in the range
        structured: true
        eta2: 0.0286606
        p: 0.000429523
        bins:
        - label: position 1/5
          mean_speed_residual: 0.00381097
          samples: 12702
        - label: position 2/5
          mean_speed_residual: 0.00179505
          samples: 8208
        - label: position 3/5
          mean_speed_residual: 0.00420647
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.00391328
          samples: 8206
        - label: position 5/5
          mean_speed_residual: 0.00192683
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 7.56623e-05
        p: 0.996697
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.0030445
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 0.00316724
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.00300298
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 0.0029688
          samples: 25129
      - name: position, periodic
        structured: true
        eta2: 0.0338627
        p: 0.000181082
        bins:
        - label: 24/rev phase 1/6
          mean_speed_residual: 0.00376288
          samples: 11993
        - label: 24/rev phase 2/6
          mean_speed_residual: 0.00291703
          samples: 7698
        - label: 24/rev phase 3/6
          mean_speed_residual: 0.00181638
          samples: 5632
        - label: 24/rev phase 4/6
          mean_speed_residual: 0.00461044
          samples: 6806
        - label: 24/rev phase 5/6
          mean_speed_residual: 0.0035765
          samples: 7032
        - label: 24/rev phase 6/6
          mean_speed_residual: 0.00137247
          samples: 9796
      structured:
      - position in the range
      - position, periodic
    after:
      rms_position: 0.000130857
      rms_speed: 0.00136414
      effective_samples: 699.951
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.124865
      conditions:
      - name: input level
        structured: false
        eta2: 0.00496282
        p: 0.190879
        bins:
        - label: low |input|
          mean_speed_residual: 6.65427e-05
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.000441477
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.000197009
          samples: 56
      - name: direction
        structured: false
        eta2: 0.0001575
        p: 0.743372
        bins:
        - label: negative
          mean_speed_residual: 7.9528e-05
          samples: 24059
        - label: positive
          mean_speed_residual: 0.000113557
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.0013023
        p: 0.822871
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.000307163
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: -7.18879e-05
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 0.000105006
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 3.04079e-05
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 0.000668496
        p: 0.494545
        bins:
        - label: near zero
          mean_speed_residual: -0.000129864
          samples: 1228
        - label: moving
          mean_speed_residual: 9.662e-05
          samples: 48338
      - name: position in the range
        structured: true
        eta2: 0.064603
        p: 3.08122e-09
        bins:
        - label: position 1/5
          mean_speed_residual: 0.000608921
          samples: 12702
        - label: position 2/5
          mean_speed_residual: -0.000385059
          samples: 8208
        - label: position 3/5
          mean_speed_residual: -8.69885e-05
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.000151654
          samples: 8206
        - label: position 5/5
          mean_speed_residual: -4.63613e-05
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.00229738
        p: 0.657768
        bins:
        - label: < 20 ms
          mean_speed_residual: 5.99178e-05
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 0.000245532
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.000135695
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 3.51445e-05
          samples: 25129
      - name: position, periodic
        structured: true
        eta2: 0.095369
        p: 1.47222e-13
        bins:
        - label: 24/rev phase 1/6
          mean_speed_residual: 0.000635745
          samples: 11993
        - label: 24/rev phase 2/6
          mean_speed_residual: -0.000217585
          samples: 7698
        - label: 24/rev phase 3/6
          mean_speed_residual: -0.000580377
          samples: 5632
        - label: 24/rev phase 4/6
          mean_speed_residual: 0.00050757
          samples: 6806
        - label: 24/rev phase 5/6
          mean_speed_residual: -0.000180976
          samples: 7032
        - label: 24/rev phase 6/6
          mean_speed_residual: -2.70414e-05
          samples: 9796
      structured:
      - position in the range
      - position, periodic
  free_run:
    before:
      median_fit_pct: -101.904
      median_position_fit_pct: -101.904
      median_speed_fit_pct: 84.4846
    after:
      median_fit_pct: 96.5287
      median_position_fit_pct: 96.5287
      median_speed_fit_pct: 97.4853
    experiments:
    - id: estimation
      kind: effort-log
      before:
        position_fit_pct: -93.0818
        speed_fit_pct: 84.9031
        judged_on: position
        initial_speed: 0.010277
        steady_speeds: []
      after:
        position_fit_pct: 97.0056
        speed_fit_pct: 97.5959
        judged_on: position
        initial_speed: 0.00697997
        steady_speeds: []
    - id: validation-pulses
      kind: effort-log
      before:
        position_fit_pct: -110.726
        speed_fit_pct: 84.0661
        judged_on: position
        initial_speed: 0.00932273
        steady_speeds: []
      after:
        position_fit_pct: 96.0518
        speed_fit_pct: 97.3746
        judged_on: position
        initial_speed: 0.00600695
        steady_speeds: []
model:
  gear_ratio: 1.0
  axis: linear
  load:
    J:
      value: 92.7702
      unit: kg
    b:
      value: 216.398
      unit: N_s_per_m
    Tc:
      value: 21.4972
      unit: N
  extensions:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 158.884
      viscous_neg: 239.544
notes: []
source:
  set: emps-janot-gautier-brunot-2019
  manifest: recordings/emps/manifest.yaml
