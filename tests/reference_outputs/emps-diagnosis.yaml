# steerid 0.1.0 diagnose /tmp/ref15/recordings/emps/manifest.yaml --model /tmp/ref15/out/batch/emps/model.yaml
diagnosis:
  cause: asymmetric-viscous
  parameters:
    viscous_pos: 159.41
    viscous_neg: 239.769
  gain:
    before: 0.0007024
    after: 0.000214547
    improvement_pct: 69.4551
    unit: m
    measure: held-out position RMS (2-fold leave-experiments-out)
  candidates:
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: 0.000214547
      improvement_pct: 69.4551
      delta_bic: -2352.95
      win_share: 0.886861
      rms_in_sample: 0.000131488
      explained_share: 0.906701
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
      heldout_rms: 0.000322647
      improvement_pct: 54.0651
      delta_bic: -1323.4
      win_share: 0.784672
      rms_in_sample: 0.000269777
      explained_share: 0.788999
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
      heldout_rms: 0.000322675
      improvement_pct: 54.0611
      delta_bic: -1323.16
      win_share: 0.784672
      rms_in_sample: 0.000269822
      explained_share: 0.788962
    qualifies: true
    parameters:
      load: -3.43663
    std:
      load: 0.00647252
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1276.65
      win_share: null
      rms_in_sample: 0.000277449
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 8.97559
      center: 0.493036
    std:
      stiffness: 0.10819
      center: 0.004586
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 7.00818
      win_share: null
      rms_in_sample: 0.000682855
      explained_share: null
    qualifies: false
    parameters:
      delay: 0.000137841
    std:
      delay: 0.000141889
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 7.24369
      win_share: null
      rms_in_sample: 0.000676727
      explained_share: null
    qualifies: false
    parameters:
      stiffness: 931653.0
      damping: 1413.12
      inertia_share: 0.530339
    std:
      stiffness: 36624.3
      damping: 309.228
      inertia_share: 0.0410517
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 12.7551
      win_share: null
      rms_in_sample: 0.000682461
      explained_share: null
    qualifies: false
    parameters:
      static_friction: 25.5503
      stribeck_speed: 0.0214968
    std:
      static_friction: 0.664381
      stribeck_speed: 0.00162816
  - name: backlash
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 14.5462
      win_share: null
      rms_in_sample: 0.000677072
      explained_share: null
    qualifies: false
    parameters:
      backlash: 0.000124898
      inertia_share: 0.307696
    std:
      backlash: 8.4471e-06
      inertia_share: 0.0218688
  - name: current-limit
    status: 'not tried: does not apply to a effort-driven rig'
  - name: inductance
    status: 'not tried: does not apply to a effort-driven rig'
  verdict: 'cause: asymmetric-viscous; held-out RMS 0.000702 -> 0.000215 (69.5 % better); left unexplained:
    7089 noise floors'
  ties: []
  found:
  - name: asymmetric-viscous
    parameters:
      viscous_pos: 159.41
      viscous_neg: 239.769
  noise_floor: 3.02634e-08
  heldout_in_noise_floors: 7089.32
  unexplained_structure:
  - condition: position in the range
    eta2: 0.0710821
  heldout:
  - id: estimation
    before: 0.000698919
    after: 0.00021035
  - id: validation-pulses
    before: 0.000705864
    after: 0.000218664
  rounds:
  - base: base model
    heldout_before: 0.0007024
    winner: asymmetric-viscous
    ties: []
    candidates:
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: 0.000214547
        improvement_pct: 69.4551
        delta_bic: -2352.95
        win_share: 0.886861
        rms_in_sample: 0.000131488
        explained_share: 0.906701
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
        heldout_rms: 0.000322647
        improvement_pct: 54.0651
        delta_bic: -1323.4
        win_share: 0.784672
        rms_in_sample: 0.000269777
        explained_share: 0.788999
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
        heldout_rms: 0.000322675
        improvement_pct: 54.0611
        delta_bic: -1323.16
        win_share: 0.784672
        rms_in_sample: 0.000269822
        explained_share: 0.788962
      qualifies: true
      parameters:
        load: -3.43663
      std:
        load: 0.00647252
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1276.65
        win_share: null
        rms_in_sample: 0.000277449
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 8.97559
        center: 0.493036
      std:
        stiffness: 0.10819
        center: 0.004586
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 7.00818
        win_share: null
        rms_in_sample: 0.000682855
        explained_share: null
      qualifies: false
      parameters:
        delay: 0.000137841
      std:
        delay: 0.000141889
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 7.24369
        win_share: null
        rms_in_sample: 0.000676727
        explained_share: null
      qualifies: false
      parameters:
        stiffness: 931653.0
        damping: 1413.12
        inertia_share: 0.530339
      std:
        stiffness: 36624.3
        damping: 309.228
        inertia_share: 0.0410517
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 12.7551
        win_share: null
        rms_in_sample: 0.000682461
        explained_share: null
      qualifies: false
      parameters:
        static_friction: 25.5503
        stribeck_speed: 0.0214968
      std:
        static_friction: 0.664381
        stribeck_speed: 0.00162816
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 14.5462
        win_share: null
        rms_in_sample: 0.000677072
        explained_share: null
      qualifies: false
      parameters:
        backlash: 0.000124898
        inertia_share: 0.307696
      std:
        backlash: 8.4471e-06
        inertia_share: 0.0218688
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
        max_abs: 0.0561864
      conditions:
      - name: input level
        structured: false
        eta2: 0.00832923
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
        eta2: 0.0037496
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
          mean_speed_residual: 0.00281484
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
          mean_speed_residual: 0.00223737
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.000228131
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
      effective_samples: 686.412
      whiteness:
        white: false
        band_99pct: 0.011575
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0742477
      conditions:
      - name: input level
        structured: false
        eta2: 0.00485188
        p: 0.204398
        bins:
        - label: low |input|
          mean_speed_residual: 5.47495e-05
          samples: 43880
        - label: mid |input|
          mean_speed_residual: 0.000425326
          samples: 3322
        - label: high |input|
          mean_speed_residual: 0.000265202
          samples: 56
      - name: direction
        structured: false
        eta2: 0.00036255
        p: 0.622781
        bins:
        - label: negative
          mean_speed_residual: 5.91401e-05
          samples: 24059
        - label: positive
          mean_speed_residual: 0.000110817
          samples: 24279
      - name: direction reversal
        structured: false
        eta2: 0.000829861
        p: 0.903513
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.00035755
          samples: 707
        - label: 50-200 ms after
          mean_speed_residual: 3.86255e-06
          samples: 2104
        - label: '> 200 ms after'
          mean_speed_residual: 8.85578e-05
          samples: 40528
        - label: no reversal yet
          mean_speed_residual: 4.63523e-05
          samples: 6227
      - name: speed near zero
        structured: false
        eta2: 5.44178e-05
        p: 0.846981
        bins:
        - label: near zero
          mean_speed_residual: 2.05563e-05
          samples: 1228
        - label: moving
          mean_speed_residual: 8.50961e-05
          samples: 48338
      - name: position in the range
        structured: true
        eta2: 0.0710821
        p: 5.05797e-10
        bins:
        - label: position 1/5
          mean_speed_residual: 0.000589312
          samples: 12702
        - label: position 2/5
          mean_speed_residual: -0.000491197
          samples: 8208
        - label: position 3/5
          mean_speed_residual: -0.000123763
          samples: 6322
        - label: position 4/5
          mean_speed_residual: 0.000150253
          samples: 8206
        - label: position 5/5
          mean_speed_residual: 1.62113e-05
          samples: 12900
      - name: time since a step
        structured: false
        eta2: 0.00333268
        p: 0.514914
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.000130794
          samples: 1548
        - label: 20-100 ms
          mean_speed_residual: 4.65038e-05
          samples: 3907
        - label: 0.1-0.5 s
          mean_speed_residual: 0.000179457
          samples: 18982
        - label: '> 0.5 s'
          mean_speed_residual: 1.38487e-05
          samples: 25129
      structured:
      - position in the range
model:
  gear_ratio: 1.0
  axis: linear
  load:
    J:
      value: 92.7097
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
  manifest: /tmp/ref15/recordings/emps/manifest.yaml
