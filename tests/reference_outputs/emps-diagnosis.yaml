# steerid 0.1.0 diagnose recordings/emps/manifest.yaml --model tests/reference_outputs/emps-model.yaml
diagnosis:
  cause: asymmetric-viscous
  parameters:
    viscous_pos: 159.41
    viscous_neg: 239.769
  gain:
    before: 0.000702505
    after: 0.000213456
    improvement_pct: 69.6151
    unit: m
    measure: held-out position RMS (2-fold leave-experiments-out)
  candidates:
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: 0.000213456
      improvement_pct: 69.6151
      delta_bic: -2352.86
      win_share: 0.886861
      rms_in_sample: 0.000131488
      explained_share: 0.907676
    qualifies: true
    parameters:
      viscous_pos: 159.41
      viscous_neg: 239.769
    std:
      viscous_pos: 0.116447
      viscous_neg: 0.116705
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: 0.000323244
      improvement_pct: 53.9869
      delta_bic: -1323.34
      win_share: 0.79927
      rms_in_sample: 0.000269777
      explained_share: 0.78828
    qualifies: true
    parameters:
      coulomb_pos: 18.0499
      coulomb_neg: 24.93
    std:
      coulomb_pos: 0.0207868
      coulomb_neg: 0.0224131
  - name: constant-load
    status: fitted
    score:
      heldout_rms: 0.000323299
      improvement_pct: 53.9791
      delta_bic: -1323.1
      win_share: 0.79927
      rms_in_sample: 0.000269822
      explained_share: 0.788208
    qualifies: true
    parameters:
      load: -3.43664
    std:
      load: 0.00646447
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1276.6
      win_share: null
      rms_in_sample: 0.00027745
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 8.97556
      center: 0.493036
    std:
      stiffness: 0.10819
      center: 0.00458606
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 7.00814
      win_share: null
      rms_in_sample: 0.000682855
      explained_share: null
    qualifies: false
    parameters:
      delay: 0.000137841
    std:
      delay: 0.000144012
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 12.7799
      win_share: null
      rms_in_sample: 0.000682472
      explained_share: null
    qualifies: false
    parameters:
      static_friction: 25.5234
      stribeck_speed: 0.021443
    std:
      static_friction: 0.668089
      stribeck_speed: 0.0016524
  - name: backlash
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 14.6771
      win_share: null
      rms_in_sample: 0.000677133
      explained_share: null
    qualifies: false
    parameters:
      backlash: 0.000136751
      inertia_share: 0.307357
    std:
      backlash: 8.94777e-06
      inertia_share: 0.0238573
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 15.1244
      win_share: null
      rms_in_sample: 0.00068046
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 5861290.0
      damping: 891.972
      inertia_share: 0.661283
    std:
      stiffness: 822878.0
      damping: 780.138
      inertia_share: 0.0867617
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
      viscous_pos: 159.41
      viscous_neg: 239.769
  noise_floor: 3.02634e-08
  heldout_in_noise_floors: 7053.25
  unexplained_structure:
  - condition: position in the range
    eta2: 0.0653561
  heldout:
  - id: estimation
    before: 0.000697171
    after: 0.000207951
  - id: validation-pulses
    before: 0.0007078
    after: 0.000218822
  rounds:
  - base: base model
    heldout_before: 0.000702505
    winner: asymmetric-viscous
    ties: []
    candidates:
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: 0.000213456
        improvement_pct: 69.6151
        delta_bic: -2352.86
        win_share: 0.886861
        rms_in_sample: 0.000131488
        explained_share: 0.907676
      qualifies: true
      parameters:
        viscous_pos: 159.41
        viscous_neg: 239.769
      std:
        viscous_pos: 0.116447
        viscous_neg: 0.116705
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: 0.000323244
        improvement_pct: 53.9869
        delta_bic: -1323.34
        win_share: 0.79927
        rms_in_sample: 0.000269777
        explained_share: 0.78828
      qualifies: true
      parameters:
        coulomb_pos: 18.0499
        coulomb_neg: 24.93
      std:
        coulomb_pos: 0.0207868
        coulomb_neg: 0.0224131
    - name: constant-load
      status: fitted
      score:
        heldout_rms: 0.000323299
        improvement_pct: 53.9791
        delta_bic: -1323.1
        win_share: 0.79927
        rms_in_sample: 0.000269822
        explained_share: 0.788208
      qualifies: true
      parameters:
        load: -3.43664
      std:
        load: 0.00646447
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1276.6
        win_share: null
        rms_in_sample: 0.00027745
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 8.97556
        center: 0.493036
      std:
        stiffness: 0.10819
        center: 0.00458606
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 7.00814
        win_share: null
        rms_in_sample: 0.000682855
        explained_share: null
      qualifies: false
      parameters:
        delay: 0.000137841
      std:
        delay: 0.000144012
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 12.7799
        win_share: null
        rms_in_sample: 0.000682472
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 25.5234
        stribeck_speed: 0.021443
      std:
        static_friction: 0.668089
        stribeck_speed: 0.0016524
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 14.6771
        win_share: null
        rms_in_sample: 0.000677133
        explained_share: null
      qualifies: false
      parameters:
        backlash: 0.000136751
        inertia_share: 0.307357
      std:
        backlash: 8.94777e-06
        inertia_share: 0.0238573
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 15.1244
        win_share: null
        rms_in_sample: 0.00068046
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 5861290.0
        damping: 891.972
        inertia_share: 0.661283
      std:
        stiffness: 822878.0
        damping: 780.138
        inertia_share: 0.0867617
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
        improvement_pct: 1.72054
        delta_bic: -39.6459
        win_share: 0.583942
        rms_in_sample: 0.000126996
        explained_share: 0.0341147
      qualifies: false
      parameters:
        stiffness: 2.63032
        center: 0.199217
      std:
        stiffness: 0.0461339
        center: 0.00354874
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
        load: -0.175343
      std:
        load: 0.00919744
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
        delay: 5.0901e-12
      std:
        delay: 3.04448e-05
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 10.052
        win_share: null
        rms_in_sample: 0.000130878
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 1867920.0
        damping: 80711.7
        inertia_share: 0.05
      std:
        stiffness: 156230.0
        damping: 8724.15
        inertia_share: 0.0503513
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 12.5246
        win_share: null
        rms_in_sample: 0.000131707
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 24.4463
        stribeck_speed: 0.00162921
      std:
        static_friction: 1.37695
        stribeck_speed: 0.00109552
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 400.489
        win_share: null
        rms_in_sample: 0.000171097
        explained_share: null
      qualifies: false
      parameters:
        backlash: 0.000100062
        inertia_share: 0.55447
      std:
        backlash: 4.10881e-07
        inertia_share: 0.00456837
    - name: current-limit
      status: 'not tried: does not apply to a effort-driven rig'
    - name: inductance
      status: 'not tried: does not apply to a effort-driven rig'
  residuals:
    before:
      rms_position: 0.000682634
      rms_speed: 0.00675833
      effective_samples: 716.271
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0561863
      conditions:
      - name: input level
        structured: false
        eta2: 0.00832922
        p: 0.0578963
        bins:
        - label: low |input|
          mean_speed_residual: 0.00338117
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.00123982
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.00325595
          samples: 56
      - name: direction
        structured: false
        eta2: 0.00374959
        p: 0.105792
        bins:
        - label: negative
          mean_speed_residual: 0.002853
          samples: 24059
        - label: positive
          mean_speed_residual: 0.00358469
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.00863438
        p: 0.102247
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.0013512
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: 0.00100287
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 0.00340391
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 0.00281483
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 0.000527383
        p: 0.539382
        bins:
        - label: near zero
          mean_speed_residual: 0.00234055
          samples: 1228
        - label: moving
          mean_speed_residual: 0.00322051
          samples: 48338
      - name: position in the range
        structured: false
        eta2: 0.0240726
        p: 0.00193077
        bins:
        - label: position 1/5
          mean_speed_residual: 0.00364165
          samples: 12702
        - label: position 2/5
          mean_speed_residual: 0.00230333
          samples: 8208
        - label: position 3/5
          mean_speed_residual: 0.00359498
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.00474304
          samples: 8206
        - label: position 5/5
          mean_speed_residual: 0.00223738
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.000228132
        p: 0.983308
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.0033635
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 0.00343039
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.00323213
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 0.00312729
          samples: 25129
      structured: []
    after:
      rms_position: 0.000131485
      rms_speed: 0.0013619
      effective_samples: 686.411
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0742549
      conditions:
      - name: input level
        structured: false
        eta2: 0.00485145
        p: 0.204427
        bins:
        - label: low |input|
          mean_speed_residual: 5.47369e-05
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.000425297
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.000265189
          samples: 56
      - name: direction
        structured: false
        eta2: 0.000362929
        p: 0.622599
        bins:
        - label: negative
          mean_speed_residual: 5.9113e-05
          samples: 24059
        - label: positive
          mean_speed_residual: 0.000110817
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.000829802
        p: 0.903522
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.000357546
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: 3.85915e-06
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 8.85419e-05
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 4.63486e-05
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 5.4424e-05
        p: 0.846973
        bins:
        - label: near zero
          mean_speed_residual: 2.0539e-05
          samples: 1228
        - label: moving
          mean_speed_residual: 8.50826e-05
          samples: 48338
      - name: position in the range
        structured: true
        eta2: 0.0710836
        p: 5.0554e-10
        bins:
        - label: position 1/5
          mean_speed_residual: 0.000589312
          samples: 12702
        - label: position 2/5
          mean_speed_residual: -0.000491203
          samples: 8208
        - label: position 3/5
          mean_speed_residual: -0.000123797
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.000150223
          samples: 8206
        - label: position 5/5
          mean_speed_residual: 1.62008e-05
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.00333309
        p: 0.51486
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.000130783
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 4.64979e-05
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.000179449
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 1.38295e-05
          samples: 25129
      structured:
      - position in the range
model:
  gear_ratio: 1.0
  axis: linear
  load:
    J:
      value: 92.7098
      unit: kg
    b:
      value: 218.231
      unit: N_s_per_m
    Tc:
      value: 21.4686
      unit: N
  extensions:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 159.41
      viscous_neg: 239.769
notes: []
source:
  set: emps-janot-gautier-brunot-2019
  manifest: recordings/emps/manifest.yaml
