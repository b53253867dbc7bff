# steerid 0.1.0 diagnose recordings/emps/manifest.yaml --model tests/reference_outputs/emps-model.yaml
diagnosis:
  cause: asymmetric-viscous
  effects:
  - asymmetric-viscous
  parameters:
    viscous_pos: 158.884
    viscous_neg: 239.544
  gain:
    before: 0.000693203
    after: 0.000209768
    improvement_pct: 69.7393
    unit: m
    measure: held-out position RMS (2-fold leave-experiments-out)
  candidates:
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: 0.000209768
      improvement_pct: 69.7393
      delta_bic: -2349.25
      win_share: 0.873188
      rms_in_sample: 0.000130859
      explained_share: 0.908429
    qualifies: true
    parameters:
      viscous_pos: 158.884
      viscous_neg: 239.544
    std:
      viscous_pos: 0.114725
      viscous_neg: 0.115339
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: 0.000321764
      improvement_pct: 53.583
      delta_bic: -1292.93
      win_share: 0.789855
      rms_in_sample: 0.000273154
      explained_share: 0.784546
    qualifies: true
    parameters:
      coulomb_pos: 18.0908
      coulomb_neg: 24.9499
    std:
      coulomb_pos: 0.0207982
      coulomb_neg: 0.0225137
  - name: constant-load
    status: fitted
    score:
      heldout_rms: 0.000321765
      improvement_pct: 53.5828
      delta_bic: -1292.93
      win_share: 0.789855
      rms_in_sample: 0.000273154
      explained_share: 0.784544
    qualifies: true
    parameters:
      load: -3.43079
    std:
      load: 0.0066242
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
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 3.59677
      win_share: null
      rms_in_sample: 0.000667895
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 1447910.0
      damping: 225.116
      inertia_share: 0.420394
    std:
      stiffness: 17605.4
      damping: 31.2167
      inertia_share: 0.0194712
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
      delay: 0.00013001
    std:
      delay: 0.000139772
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
      stribeck_speed: 0.00336741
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
  verdict: 'cause: asymmetric-viscous; held-out RMS 0.000693 -> 0.00021 (69.7 % better); left unexplained:
    6931 noise floors; free run from each start (MATLAB compare) -101.9 % -> 96.5 %'
  ties: []
  found:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 158.884
      viscous_neg: 239.544
  noise_floor: 3.02634e-08
  floor:
    value: 3.02634e-08
    judged_against: noise floor
  heldout_in_noise_floors: 6931.41
  unexplained_structure:
  - condition: position, periodic
    eta2: 0.102745
  - condition: position in the range
    eta2: 0.0709418
  heldout:
  - id: estimation
    before: 0.000687005
    after: 0.000205858
  - id: validation-pulses
    before: 0.000699345
    after: 0.000213607
  rounds:
  - base: base model
    heldout_before: 0.000693203
    winner: asymmetric-viscous
    ties: []
    candidates:
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: 0.000209768
        improvement_pct: 69.7393
        delta_bic: -2349.25
        win_share: 0.873188
        rms_in_sample: 0.000130859
        explained_share: 0.908429
      qualifies: true
      parameters:
        viscous_pos: 158.884
        viscous_neg: 239.544
      std:
        viscous_pos: 0.114725
        viscous_neg: 0.115339
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: 0.000321764
        improvement_pct: 53.583
        delta_bic: -1292.93
        win_share: 0.789855
        rms_in_sample: 0.000273154
        explained_share: 0.784546
      qualifies: true
      parameters:
        coulomb_pos: 18.0908
        coulomb_neg: 24.9499
      std:
        coulomb_pos: 0.0207982
        coulomb_neg: 0.0225137
    - name: constant-load
      status: fitted
      score:
        heldout_rms: 0.000321765
        improvement_pct: 53.5828
        delta_bic: -1292.93
        win_share: 0.789855
        rms_in_sample: 0.000273154
        explained_share: 0.784544
      qualifies: true
      parameters:
        load: -3.43079
      std:
        load: 0.0066242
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
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 3.59677
        win_share: null
        rms_in_sample: 0.000667895
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 1447910.0
        damping: 225.116
        inertia_share: 0.420394
      std:
        stiffness: 17605.4
        damping: 31.2167
        inertia_share: 0.0194712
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
        delay: 0.00013001
      std:
        delay: 0.000139772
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
        stribeck_speed: 0.00336741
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
    heldout_before: 0.000209616
    winner: null
    ties: []
    candidates:
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: 0.000205854
        improvement_pct: 1.79476
        delta_bic: -45.4551
        win_share: 0.557971
        rms_in_sample: 0.000125852
        explained_share: 0.0355731
      qualifies: false
      parameters:
        stiffness: 2.90868
        center: 0.185683
      std:
        stiffness: 0.0442403
        center: 0.00312253
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: 0.000209253
        improvement_pct: 0.173244
        delta_bic: -0.959477
        win_share: 0.528986
        rms_in_sample: 0.000130411
        explained_share: 0.00346187
      qualifies: false
      parameters:
        coulomb_pos: 21.3331
        coulomb_neg: 21.7376
      std:
        coulomb_pos: 0.0135956
        coulomb_neg: 0.014031
    - name: constant-load
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -0.959272
        win_share: null
        rms_in_sample: 0.000130411
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        load: -0.202349
      std:
        load: 0.00886744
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
        delay: 8.52062e-10
      std:
        delay: 3.05959e-05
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
        static_friction: 32.4337
        stribeck_speed: 0.000735512
      std:
        static_friction: 1.31013
        stribeck_speed: 0.000145252
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 19.1444
        win_share: null
        rms_in_sample: 0.000131044
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 84188300.0
        damping: 12068.2
        inertia_share: 0.128848
      std:
        stiffness: 64983000.0
        damping: 46565.7
        inertia_share: 0.00486063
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
        max_abs: 0.0689495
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
        eta2: 0.00338538
        p: 0.123985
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
        eta2: 7.56625e-05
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
        p: 0.000181083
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
          mean_speed_residual: 6.65426e-05
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.000441477
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.000197009
          samples: 56
      - name: direction
        structured: false
        eta2: 0.000157499
        p: 0.743372
        bins:
        - label: negative
          mean_speed_residual: 7.95279e-05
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
          mean_speed_residual: 3.04078e-05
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
          mean_speed_residual: 9.66199e-05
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
          mean_speed_residual: -8.69887e-05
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
          mean_speed_residual: 5.99177e-05
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 0.000245532
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.000135694
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 3.51444e-05
          samples: 25129
      - name: position, periodic
        structured: true
        eta2: 0.0953691
        p: 1.4722e-13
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
          mean_speed_residual: -0.000180977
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
