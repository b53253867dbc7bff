# steerid 0.1.0 diagnose recordings/example/manifest.yaml --model /tmp/ref15/out/model.yaml
diagnosis:
  cause: none
  parameters: {}
  gain:
    before: 0.0108234
    after: 0.0108234
    improvement_pct: 0.0
    unit: rad
    measure: held-out position RMS (4-fold leave-experiments-out)
  candidates:
  - name: backlash
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -2184.67
      win_share: null
      rms_in_sample: 0.00384483
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      backlash: 0.00148807
    std:
      backlash: 0.000196382
  - name: asymmetric-viscous
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -17.4924
      win_share: null
      rms_in_sample: 0.0064998
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      viscous_pos: 0.00219928
      viscous_neg: 0.00220006
    std:
      viscous_pos: 9.01638e-08
      viscous_neg: 1.57541e-07
  - name: dead-time
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: -1.23463
      win_share: null
      rms_in_sample: 0.00652474
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      delay: 5.25747e-05
    std:
      delay: 1.09162e-05
  - name: constant-load
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 1.71403
      win_share: null
      rms_in_sample: 0.00652928
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      load: 1.77233e-06
    std:
      load: 4.50242e-07
  - name: asymmetric-friction
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 1.71403
      win_share: null
      rms_in_sample: 0.00652928
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      coulomb_pos: 0.100085
      coulomb_neg: 0.100082
    std:
      coulomb_pos: 9.51162e-07
      coulomb_neg: 1.30109e-06
  - name: centering-spring
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 14.7509
      win_share: null
      rms_in_sample: 0.00653756
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      stiffness: 2.91497e-09
      center: -77.4177
    std:
      stiffness: 5.75253e-08
      center: 1481.56
  - name: stribeck
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 15.3205
      win_share: null
      rms_in_sample: 0.00653843
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      static_friction: 0.0765518
      stribeck_speed: 7.44285
    std:
      static_friction: 0.0
      stribeck_speed: 0.0
  - name: inductance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 566.613
      win_share: null
      rms_in_sample: 0.00745877
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      inductance: 2.50287e-09
    std:
      inductance: 0.0
  - name: compliance
    status: fitted
    score:
      heldout_rms: null
      improvement_pct: null
      delta_bic: 4117.67
      win_share: null
      rms_in_sample: 0.0171885
      explained_share: null
    qualifies: false
    negligible: true
    parameters:
      stiffness: 14.744
      damping: 0.0363968
    std:
      stiffness: 0.256938
      damping: 0.000957692
  verdict: 'the model is adequate: no extension beats it on held-out data beyond what noise explains (held-out
    RMS 0.0108, noise floor 0.0083)'
  ties: []
  found: []
  noise_floor: 0.00826602
  heldout_in_noise_floors: 1.30938
  unexplained_structure: []
  heldout:
  - id: ol-04V
    before: 0.0149221
    after: 0.0149221
  - id: ol-16V
    before: 0.00258192
    after: 0.00258192
  - id: ol-06V
    before: 0.0136191
    after: 0.0136191
  - id: ol-20V
    before: 0.00356511
    after: 0.00356511
  - id: ol-09V
    before: 0.0188156
    after: 0.0188156
  - id: ol-mixed
    before: 0.00435702
    after: 0.00435702
  - id: ol-12V
    before: 0.00540584
    after: 0.00540584
  - id: loaded-breakaway
    before: 0.0033493
    after: 0.0033493
  rounds:
  - base: base + current-limit
    heldout_before: 0.0108234
    winner: null
    ties: []
    candidates:
    - name: backlash
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -2184.67
        win_share: null
        rms_in_sample: 0.00384483
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        backlash: 0.00148807
      std:
        backlash: 0.000196382
    - name: asymmetric-viscous
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -17.4924
        win_share: null
        rms_in_sample: 0.0064998
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        viscous_pos: 0.00219928
        viscous_neg: 0.00220006
      std:
        viscous_pos: 9.01638e-08
        viscous_neg: 1.57541e-07
    - name: dead-time
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: -1.23463
        win_share: null
        rms_in_sample: 0.00652474
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        delay: 5.25747e-05
      std:
        delay: 1.09162e-05
    - name: constant-load
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 1.71403
        win_share: null
        rms_in_sample: 0.00652928
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        load: 1.77233e-06
      std:
        load: 4.50242e-07
    - name: asymmetric-friction
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 1.71403
        win_share: null
        rms_in_sample: 0.00652928
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        coulomb_pos: 0.100085
        coulomb_neg: 0.100082
      std:
        coulomb_pos: 9.51162e-07
        coulomb_neg: 1.30109e-06
    - name: centering-spring
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 14.7509
        win_share: null
        rms_in_sample: 0.00653756
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        stiffness: 2.91497e-09
        center: -77.4177
      std:
        stiffness: 5.75253e-08
        center: 1481.56
    - name: stribeck
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 15.3205
        win_share: null
        rms_in_sample: 0.00653843
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        static_friction: 0.0765518
        stribeck_speed: 7.44285
      std:
        static_friction: 0.0
        stribeck_speed: 0.0
    - name: inductance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 566.613
        win_share: null
        rms_in_sample: 0.00745877
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        inductance: 2.50287e-09
      std:
        inductance: 0.0
    - name: compliance
      status: fitted
      score:
        heldout_rms: null
        improvement_pct: null
        delta_bic: 4117.67
        win_share: null
        rms_in_sample: 0.0171885
        explained_share: null
      qualifies: false
      negligible: true
      parameters:
        stiffness: 14.744
        damping: 0.0363968
      std:
        stiffness: 0.256938
        damping: 0.000957692
  residuals:
    before:
      rms_position: 0.00653371
      rms_speed: 0.0368446
      effective_samples: 2122.18
      whiteness:
        white: false
        band_99pct: 0.0346785
        share_of_lags_outside: 1.0
      input_cross_correlation:
        correlated: true
        max_abs: 0.0911577
      conditions:
      - name: input level
        structured: false
        eta2: 0.000877374
        p: 0.624699
        bins:
        - label: low |input|
          mean_speed_residual: 0.00153838
          samples: 1503
        - label: mid |input|
          mean_speed_residual: -7.09775e-05
          samples: 822
        - label: high |input|
          mean_speed_residual: -5.44486e-05
          samples: 474
      - name: direction
        structured: false
        eta2: 0.000125646
        p: 0.669867
        bins:
        - label: negative
          mean_speed_residual: 0.000877404
          samples: 1807
        - label: positive
          mean_speed_residual: 2.36299e-05
          samples: 1969
      - name: direction reversal
        structured: false
        eta2: 0.00012468
        p: 0.97382
        bins:
        - label: < 50 ms after
          mean_speed_residual: 0.00118993
          samples: 93
        - label: 50-200 ms after
          mean_speed_residual: 0.00120994
          samples: 272
        - label: '> 200 ms after'
          mean_speed_residual: -0.000148068
          samples: 1619
        - label: no reversal yet
          mean_speed_residual: 0.000631281
          samples: 2680
      - name: speed near zero
        structured: false
        eta2: 2.01554e-06
        p: 0.952144
        bins:
        - label: near zero
          mean_speed_residual: 0.000292659
          samples: 888
        - label: moving
          mean_speed_residual: 0.000432202
          samples: 3776
      - name: position in the range
        structured: false
        eta2: 0.00130004
        p: 0.757419
        bins:
        - label: position 1/5
          mean_speed_residual: -0.00161114
          samples: 784
        - label: position 2/5
          mean_speed_residual: 4.4506e-06
          samples: 1385
        - label: position 3/5
          mean_speed_residual: 0.00187642
          samples: 944
        - label: position 4/5
          mean_speed_residual: 0.00231213
          samples: 455
        - label: position 5/5
          mean_speed_residual: 0.000315439
          samples: 208
      - name: time since a step
        structured: false
        eta2: 0.000479909
        p: 0.835575
        bins:
        - label: < 20 ms
          mean_speed_residual: 0.0018934
          samples: 129
        - label: 20-100 ms
          mean_speed_residual: -0.000487306
          samples: 472
        - label: 0.1-0.5 s
          mean_speed_residual: -0.00037492
          samples: 1962
        - label: '> 0.5 s'
          mean_speed_residual: 0.0012438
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
      value: 0.049993
      unit: kg_m2
    b:
      value: 0.0499055
      unit: N_m_s_per_rad
    Tc:
      value: 0.400523
      unit: N_m
  extensions:
  - name: current-limit
    parameters:
      current_limit: 4.99872
notes:
- the base model's held-out error (0.0108) is at the noise floor (0.00827)
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
