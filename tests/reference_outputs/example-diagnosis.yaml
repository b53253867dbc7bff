# steerid 0.1.0 diagnose recordings/example/manifest.yaml --model tests/reference_outputs/example-model.yaml
diagnosis:
  cause: none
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
      delta_bic: -3274.79
      win_share: null
      rms_in_sample: 0.00309023
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      backlash: 0.00148808
    std:
      backlash: 0.000146887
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
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -4.76649
      win_share: null
      rms_in_sample: 0.00521057
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      delay: 4.85941e-05
    std:
      delay: 8.37103e-06
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1.74804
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
      load: 1.81689e-06
    std:
      load: 3.58399e-07
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 16.2318
      win_share: null
      rms_in_sample: 0.00522061
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      static_friction: 0.0793806
      stribeck_speed: 13.6821
    std:
      static_friction: 0.0
      stribeck_speed: 0.0
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 16.2392
      win_share: null
      rms_in_sample: 0.00522061
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      stiffness: 5.17619e-17
      center: -14.3676
    std:
      stiffness: 0.0
      center: 12553600000.0
  - name: inductance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 966.512
      win_share: null
      rms_in_sample: 0.0060242
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      inductance: 2.36667e-09
    std:
      inductance: 0.0
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 6568.63
      win_share: null
      rms_in_sample: 0.0138939
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      stiffness: 14.7441
      damping: 0.0360103
    std:
      stiffness: 0.200145
      damping: 0.000744223
  verdict: 'the model is adequate: no extension beats it on held-out data beyond what noise explains (held-out
    RMS 0.00846, noise floor 0.0081)'
  ties: []
  found: []
  noise_floor: 0.00808018
  heldout_in_noise_floors: 1.04698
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
        delta_bic: -3274.79
        win_share: null
        rms_in_sample: 0.00309023
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        backlash: 0.00148808
      std:
        backlash: 0.000146887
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
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -4.76649
        win_share: null
        rms_in_sample: 0.00521057
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        delay: 4.85941e-05
      std:
        delay: 8.37103e-06
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1.74804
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
        load: 1.81689e-06
      std:
        load: 3.58399e-07
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 16.2318
        win_share: null
        rms_in_sample: 0.00522061
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        static_friction: 0.0793806
        stribeck_speed: 13.6821
      std:
        static_friction: 0.0
        stribeck_speed: 0.0
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 16.2392
        win_share: null
        rms_in_sample: 0.00522061
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        stiffness: 5.17619e-17
        center: -14.3676
      std:
        stiffness: 0.0
        center: 12553600000.0
    - name: inductance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 966.512
        win_share: null
        rms_in_sample: 0.0060242
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        inductance: 2.36667e-09
      std:
        inductance: 0.0
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 6568.63
        win_share: null
        rms_in_sample: 0.0138939
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        stiffness: 14.7441
        damping: 0.0360103
      std:
        stiffness: 0.200145
        damping: 0.000744223
  residuals:
    before:
      rms_position: 0.00653376
      rms_speed: 0.0368403
      effective_samples: 2122.82
      whiteness:
        white: false
        band_99pct: 0.0346785
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0920856
      conditions:
      - name: input level
        structured: false
        eta2: 0.000879247
        p: 0.623983
        bins:
        - label: low |input|
          mean_speed_residual: 0.00153688
          samples: 1503
        - label: mid |input|
          mean_speed_residual: -6.32197e-05
          samples: 822
        - label: high |input|
          mean_speed_residual: -7.60432e-05
          samples: 474
      - name: direction
        structured: false
        eta2: 0.000117398
        p: 0.680222
        bins:
        - label: negative
          mean_speed_residual: 0.000860023
          samples: 1807
        - label: positive
          mean_speed_residual: 3.48736e-05
          samples: 1969
      - name: direction reversal
        structured: false
        eta2: 0.000125932
        p: 0.973431
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.00117398
          samples: 93
        - label: 50-200 ms after
          mean_speed_residual: 0.00118178
          samples: 272
        - label: '> 200 ms after'
          mean_speed_residual: -0.00015773
          samples: 1619
        - label: no reversal yet
          mean_speed_residual: 0.00063574
          samples: 2680
      - name: speed near zero
        structured: false
        eta2: 2.06142e-06
        p: 0.951596
        bins:
        - label: near zero
          mean_speed_residual: 0.000288643
          samples: 888
        - label: moving
          mean_speed_residual: 0.000429748
          samples: 3776
      - name: position in the range
        structured: false
        eta2: 0.00126547
        p: 0.766504
        bins:
        - label: position 1/5
          mean_speed_residual: -0.00157016
          samples: 784
        - label: position 2/5
          mean_speed_residual: -1.80827e-06
          samples: 1385
        - label: position 3/5
          mean_speed_residual: 0.00184695
          samples: 944
        - label: position 4/5
          mean_speed_residual: 0.00231743
          samples: 455
        - label: position 5/5
          mean_speed_residual: 0.000280219
          samples: 208
      - name: time since a step
        structured: false
        eta2: 0.000480459
        p: 0.835276
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.00188935
          samples: 129
        - label: 20-100 ms
          mean_speed_residual: -0.000491854
          samples: 472
        - label: 0.1-0.5 s
          mean_speed_residual: -0.000377716
          samples: 1962
        - label: '> 0.5 s'
          mean_speed_residual: 0.00124158
          samples: 2101
      structured: []
    after: null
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
      value: 0.0300016
      unit: s
    Jm:
      value: 6.01098e-05
      unit: kg_m2
    R:
      value: 2.0
      unit: ohm
  gear_ratio: 5.0
  load:
    J:
      value: 0.0499932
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
- the base model's held-out error (0.00846) is at the noise floor (0.00808)
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
