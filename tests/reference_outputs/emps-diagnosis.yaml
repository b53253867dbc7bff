# steerid 0.1.0 diagnose recordings/emps/manifest.yaml --model tests/reference_outputs/emps-model.yaml
diagnosis:
  cause: asymmetric-viscous
  parameters:
    viscous_pos: 159.413
    viscous_neg: 239.772
  gain:
    before: 0.000702821
    after: 0.000213456
    improvement_pct: 69.6287
    unit: m
    measure: held-out position RMS (2-fold leave-experiments-out)
  candidates:
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: 0.000213456
      improvement_pct: 69.6287
      delta_bic: -2352.9
      win_share: 0.879562
      rms_in_sample: 0.000131488
      explained_share: 0.907759
    qualifies: true
    parameters:
      viscous_pos: 159.413
      viscous_neg: 239.772
    std:
      viscous_pos: 0.116448
      viscous_neg: 0.116705
  - name: constant-load
    status: fitted
    score:
      heldout_rms: 0.000323688
      improvement_pct: 53.9444
      delta_bic: -1323.97
      win_share: 0.79927
      rms_in_sample: 0.000269666
      explained_share: 0.787888
    qualifies: true
    parameters:
      load: -3.43982
    std:
      load: 0.00646533
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: 0.000323689
      improvement_pct: 53.9443
      delta_bic: -1323.99
      win_share: 0.79927
      rms_in_sample: 0.000269663
      explained_share: 0.787888
    qualifies: true
    parameters:
      coulomb_pos: 18.108
      coulomb_neg: 24.9876
    std:
      coulomb_pos: 0.0208074
      coulomb_neg: 0.0223751
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1276.64
      win_share: null
      rms_in_sample: 0.00027745
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 8.97556
      center: 0.493037
    std:
      stiffness: 0.10819
      center: 0.00458606
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 8.59111
      win_share: null
      rms_in_sample: 0.000683629
      explained_share: null
    qualifies: false
    parameters:
      delay: 0.00049917
    std:
      delay: 0.000142032
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 12.6971
      win_share: null
      rms_in_sample: 0.000682452
      explained_share: null
    qualifies: false
    parameters:
      static_friction: 24.1966
      stribeck_speed: 0.0114075
    std:
      static_friction: 1.85853
      stribeck_speed: 0.00562621
  - name: backlash
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 14.5442
      win_share: null
      rms_in_sample: 0.00067709
      explained_share: null
    qualifies: false
    parameters:
      backlash: 0.000130468
      inertia_share: 0.306398
    std:
      backlash: 8.79804e-06
      inertia_share: 0.0234804
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 14.9049
      win_share: null
      rms_in_sample: 0.000680375
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 4951930.0
      damping: 4073.06
      inertia_share: 0.419153
    std:
      stiffness: 1227500.0
      damping: 4752.85
      inertia_share: 0.155722
  - name: current-limit
    status: 'not tried: does not apply to a effort-driven rig'
  - name: inductance
    status: 'not tried: does not apply to a effort-driven rig'
  verdict: 'cause: asymmetric-viscous; held-out RMS 0.000703 -> 0.000213 (69.6 % better); left unexplained:
    7053 noise floors'
  ties: []
  found:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 159.413
      viscous_neg: 239.772
  noise_floor: 3.02634e-08
  heldout_in_noise_floors: 7053.25
  unexplained_structure:
  - condition: position in the range
    eta2: 0.065356
  heldout:
  - id: estimation
    before: 0.00069719
    after: 0.000207951
  - id: validation-pulses
    before: 0.000708408
    after: 0.000218822
  rounds:
  - base: base model
    heldout_before: 0.000702821
    winner: asymmetric-viscous
    ties: []
    candidates:
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: 0.000213456
        improvement_pct: 69.6287
        delta_bic: -2352.9
        win_share: 0.879562
        rms_in_sample: 0.000131488
        explained_share: 0.907759
      qualifies: true
      parameters:
        viscous_pos: 159.413
        viscous_neg: 239.772
      std:
        viscous_pos: 0.116448
        viscous_neg: 0.116705
    - name: constant-load
      status: fitted
      score:
        heldout_rms: 0.000323688
        improvement_pct: 53.9444
        delta_bic: -1323.97
        win_share: 0.79927
        rms_in_sample: 0.000269666
        explained_share: 0.787888
      qualifies: true
      parameters:
        load: -3.43982
      std:
        load: 0.00646533
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: 0.000323689
        improvement_pct: 53.9443
        delta_bic: -1323.99
        win_share: 0.79927
        rms_in_sample: 0.000269663
        explained_share: 0.787888
      qualifies: true
      parameters:
        coulomb_pos: 18.108
        coulomb_neg: 24.9876
      std:
        coulomb_pos: 0.0208074
        coulomb_neg: 0.0223751
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1276.64
        win_share: null
        rms_in_sample: 0.00027745
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 8.97556
        center: 0.493037
      std:
        stiffness: 0.10819
        center: 0.00458606
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 8.59111
        win_share: null
        rms_in_sample: 0.000683629
        explained_share: null
      qualifies: false
      parameters:
        delay: 0.00049917
      std:
        delay: 0.000142032
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 12.6971
        win_share: null
        rms_in_sample: 0.000682452
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 24.1966
        stribeck_speed: 0.0114075
      std:
        static_friction: 1.85853
        stribeck_speed: 0.00562621
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 14.5442
        win_share: null
        rms_in_sample: 0.00067709
        explained_share: null
      qualifies: false
      parameters:
        backlash: 0.000130468
        inertia_share: 0.306398
      std:
        backlash: 8.79804e-06
        inertia_share: 0.0234804
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 14.9049
        win_share: null
        rms_in_sample: 0.000680375
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 4951930.0
        damping: 4073.06
        inertia_share: 0.419153
      std:
        stiffness: 1227500.0
        damping: 4752.85
        inertia_share: 0.155722
    - name: current-limit
      status: 'not tried: does not apply to a effort-driven rig'
    - name: inductance
      status: 'not tried: does not apply to a effort-driven rig'
  - base: base + asymmetric-viscous
    heldout_before: 0.000213488
    winner: null
    ties: []
    candidates:
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: 0.000209815
        improvement_pct: 1.7206
        delta_bic: -39.6461
        win_share: 0.580292
        rms_in_sample: 0.000126996
        explained_share: 0.034116
      qualifies: false
      parameters:
        stiffness: 2.62895
        center: 0.199541
      std:
        stiffness: 0.0461337
        center: 0.00355262
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 1.31254
        win_share: null
        rms_in_sample: 0.000131281
        explained_share: null
      qualifies: false
      parameters:
        coulomb_pos: 21.3192
        coulomb_neg: 21.6699
      std:
        coulomb_pos: 0.013801
        coulomb_neg: 0.0146831
    - name: constant-load
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 1.31254
        win_share: null
        rms_in_sample: 0.000131281
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        load: -0.175346
      std:
        load: 0.00919734
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 6.57404
        win_share: null
        rms_in_sample: 0.000131764
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        delay: 1.41065e-10
      std:
        delay: 3.04448e-05
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 10.0516
        win_share: null
        rms_in_sample: 0.000130878
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 1885510.0
        damping: 80565.4
        inertia_share: 0.05
      std:
        stiffness: 156932.0
        damping: 8694.6
        inertia_share: 0.050078
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 12.5228
        win_share: null
        rms_in_sample: 0.000131707
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 24.7069
        stribeck_speed: 0.00156404
      std:
        static_friction: 1.36668
        stribeck_speed: 0.000961647
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 38.0934
        win_share: null
        rms_in_sample: 0.000132854
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        backlash: 4.15273e-06
        inertia_share: 0.163473
      std:
        backlash: 1.27381e-06
        inertia_share: 0.052383
    - name: current-limit
      status: 'not tried: does not apply to a effort-driven rig'
    - name: inductance
      status: 'not tried: does not apply to a effort-driven rig'
  residuals:
    before:
      rms_position: 0.000682653
      rms_speed: 0.0067586
      effective_samples: 716.283
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0554916
      conditions:
      - name: input level
        structured: false
        eta2: 0.00830304
        p: 0.0584167
        bins:
        - label: low |input|
          mean_speed_residual: 0.00338332
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.00124567
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.00325573
          samples: 56
      - name: direction
        structured: false
        eta2: 0.00364087
        p: 0.110993
        bins:
        - label: negative
          mean_speed_residual: 0.00286058
          samples: 24059
        - label: positive
          mean_speed_residual: 0.00358149
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.00864488
        p: 0.101905
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.00134853
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: 0.00100549
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 0.00340613
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 0.00281588
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 0.000534946
        p: 0.536483
        bins:
        - label: near zero
          mean_speed_residual: 0.00233654
          samples: 1228
        - label: moving
          mean_speed_residual: 0.00322268
          samples: 48338
      - name: position in the range
        structured: false
        eta2: 0.0240011
        p: 0.00197515
        bins:
        - label: position 1/5
          mean_speed_residual: 0.00362642
          samples: 12702
        - label: position 2/5
          mean_speed_residual: 0.00229533
          samples: 8208
        - label: position 3/5
          mean_speed_residual: 0.00360344
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.00475447
          samples: 8206
        - label: position 5/5
          mean_speed_residual: 0.00225417
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.000229541
        p: 0.983157
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.00336255
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 0.00343501
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.00323373
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 0.0031294
          samples: 25129
      structured: []
    after:
      rms_position: 0.000131485
      rms_speed: 0.00136192
      effective_samples: 686.396
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0742548
      conditions:
      - name: input level
        structured: false
        eta2: 0.00485078
        p: 0.204479
        bins:
        - label: low |input|
          mean_speed_residual: 5.47131e-05
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.000425254
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.000265165
          samples: 56
      - name: direction
        structured: false
        eta2: 0.000361809
        p: 0.62314
        bins:
        - label: negative
          mean_speed_residual: 5.91274e-05
          samples: 24059
        - label: positive
          mean_speed_residual: 0.000110752
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.000830005
        p: 0.903494
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.000357552
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: 3.8751e-06
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 8.85211e-05
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 4.62779e-05
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 5.44174e-05
        p: 0.846983
        bins:
        - label: near zero
          mean_speed_residual: 2.05166e-05
          samples: 1228
        - label: moving
          mean_speed_residual: 8.50574e-05
          samples: 48338
      - name: position in the range
        structured: true
        eta2: 0.0710776
        p: 5.06852e-10
        bins:
        - label: position 1/5
          mean_speed_residual: 0.000589278
          samples: 12702
        - label: position 2/5
          mean_speed_residual: -0.000491191
          samples: 8208
        - label: position 3/5
          mean_speed_residual: -0.000123893
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.000150199
          samples: 8206
        - label: position 5/5
          mean_speed_residual: 1.61945e-05
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.00333397
        p: 0.514753
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.00013076
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 4.65165e-05
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.000179437
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 1.37879e-05
          samples: 25129
      structured:
      - position in the range
model:
  gear_ratio: 1.0
  axis: linear
  load:
    J:
      value: 92.7095
      unit: kg
    b:
      value: 218.231
      unit: N_s_per_m
    Tc:
      value: 21.4684
      unit: N
  extensions:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 159.413
      viscous_neg: 239.772
notes: []
source:
  set: emps-janot-gautier-brunot-2019
  manifest: recordings/emps/manifest.yaml
