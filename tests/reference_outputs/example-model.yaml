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
    std: 2.05647e-06
  Jm:
    value: 6.01098e-05
    unit: kg_m2
    std: 1.04268e-07
  R:
    value: 2.0
    unit: ohm
gear_ratio: 5.0
load:
  J:
    value: 0.0499735
    unit: kg_m2
    std: 6.46987e-05
    std_data: 1.37924e-06
    std_jackknife: 1.13976e-05
  b:
    value: 0.0498835
    unit: N_m_s_per_rad
    std: 9.16329e-05
    std_data: 2.4229e-06
    std_jackknife: 6.83311e-05
  Tc:
    value: 0.400565
    unit: N_m
    std: 0.000670491
    std_data: 5.80431e-06
    std_jackknife: 0.0002353
  side: steering column
extensions:
- name: current-limit
  parameters:
    current_limit: 4.99668
shaft:
  J:
    value: 0.00205905
    unit: kg_m2
  b:
    value: 0.00219808
    unit: N_m_s_per_rad
  Tc:
    value: 0.100094
    unit: N_m
fit:
  method: 'output error: simulated position against the encoder, bounded least squares, each experiment
    simulated whole from its logged start'
  start:
    J:
      value: 0.0508513
      unit: kg_m2
      std: 6.67986e-05
    b:
      value: 0.0493188
      unit: N_m_s_per_rad
      std: 0.000341322
    Tc:
      value: 0.40075
      unit: N_m
      std: 0.00126749
  start_method: IDIM-LS (inverse dynamics, zero-phase filtered states)
  tc_start_from: loaded-breakaway
  correlations:
    J-b: 0.751837
    J-Tc: 0.936182
    b-Tc: 0.705494
  experiments:
  - id: ol-04V
    kind: open-loop-step
    role: fit
    samples: 1041
    fit_pct: 99.7702
    rms_position: 0.00647713
    speed_fit_pct: 99.5198
    heldout_fit_pct: 99.5158
    heldout_rms_position: 0.0136493
  - id: ol-06V
    kind: open-loop-step
    role: fit
    samples: 841
    fit_pct: 99.8972
    rms_position: 0.00861022
    speed_fit_pct: 99.8194
    heldout_fit_pct: 99.8724
    heldout_rms_position: 0.010687
  - id: ol-09V
    kind: open-loop-step
    role: fit
    samples: 601
    fit_pct: 99.8553
    rms_position: 0.0145543
    speed_fit_pct: 99.8118
    heldout_fit_pct: 99.8154
    heldout_rms_position: 0.0185627
  - id: ol-12V
    kind: open-loop-step
    role: fit
    samples: 521
    fit_pct: 99.9837
    rms_position: 0.00175312
    speed_fit_pct: 99.8017
    heldout_fit_pct: 99.9796
    heldout_rms_position: 0.00219821
  - id: ol-16V
    kind: open-loop-step
    role: fit
    samples: 461
    fit_pct: 99.911
    rms_position: 0.00696495
    speed_fit_pct: 99.7697
    heldout_fit_pct: 99.8972
    heldout_rms_position: 0.00804093
  - id: ol-20V
    kind: open-loop-step
    role: fit
    samples: 421
    fit_pct: 99.8779
    rms_position: 0.00713225
    speed_fit_pct: 99.7014
    heldout_fit_pct: 99.8704
    heldout_rms_position: 0.0075695
  - id: ol-mixed
    kind: open-loop-step
    role: fit
    samples: 721
    fit_pct: 99.9562
    rms_position: 0.00284016
    speed_fit_pct: 99.6563
    heldout_fit_pct: 99.9552
    heldout_rms_position: 0.00290143
  - id: closed-loop
    kind: closed-loop
    role: validation
    samples: 3201
    fit_pct: 99.9694
    rms_position: 0.00661244
    speed_fit_pct: 99.8662
  holdout:
    method: leave-one-experiment-out
    median_fit_pct: 99.8724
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
    std: 0.000670491
warnings: []
notes: []
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
