# steerid 0.1.0 fit-motor recordings/example/manifest.yaml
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
    spread: 9.22104e-06
    trials: 20
  Jm:
    value: 6.01097e-05
    unit: kg_m2
    std: 1.04268e-07
  R:
    value: 2.0
    unit: ohm
drive:
  delay:
    value: 7.49251e-06
    unit: s
    std: 7.27485e-05
  delay_modelled: false
  current_limit:
    value: 4.99663
    unit: A
    std: 0.00030791
extensions:
- name: current-limit
  parameters:
    current_limit: 4.99663
steps:
- id: step-02p0V-1
  voltage_V: 2.00015
  tau_s: 0.0300175
  tau_std_s: 1.3318e-05
  steady_speed_rad_per_s: 20.0001
  delay_s: -5.54316e-06
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000428498
- id: step-02p0V-2
  voltage_V: 1.99889
  tau_s: 0.029974
  tau_std_s: 1.33266e-05
  steady_speed_rad_per_s: 19.9995
  delay_s: 0.00043452
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000417443
- id: step-04p0V-1
  voltage_V: 3.99769
  tau_s: 0.030009
  tau_std_s: 5.32429e-06
  steady_speed_rad_per_s: 49.9999
  delay_s: -0.000322202
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000458312
- id: step-04p0V-2
  voltage_V: 3.99986
  tau_s: 0.0300141
  tau_std_s: 5.3232e-06
  steady_speed_rad_per_s: 50.0009
  delay_s: -0.000442322
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000453799
- id: step-06p0V-1
  voltage_V: 5.99959
  tau_s: 0.0299916
  tau_std_s: 3.32779e-06
  steady_speed_rad_per_s: 79.9994
  delay_s: -0.000276265
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.00045604
- id: step-06p0V-2
  voltage_V: 6.00093
  tau_s: 0.0300064
  tau_std_s: 3.33168e-06
  steady_speed_rad_per_s: 80.0
  delay_s: 0.000396856
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000433657
- id: step-08p0V-1
  voltage_V: 8.0008
  tau_s: 0.0300057
  tau_std_s: 2.42337e-06
  steady_speed_rad_per_s: 110.0
  delay_s: 0.000483
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000450565
- id: step-08p0V-2
  voltage_V: 8.00026
  tau_s: 0.0300104
  tau_std_s: 2.42016e-06
  steady_speed_rad_per_s: 110.001
  delay_s: -0.000313458
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000446055
- id: step-10p0V-1
  voltage_V: 10.0016
  tau_s: 0.030004
  tau_std_s: 1.90328e-06
  steady_speed_rad_per_s: 140.001
  delay_s: 0.000236951
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000441798
- id: step-10p0V-2
  voltage_V: 9.99827
  tau_s: 0.030003
  tau_std_s: 1.90123e-06
  steady_speed_rad_per_s: 140.0
  delay_s: -0.000405615
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000453846
- id: step-12p0V-1
  voltage_V: 12.0
  tau_s: 0.0300043
  tau_std_s: 1.56568e-06
  steady_speed_rad_per_s: 170.0
  delay_s: -0.000225586
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000441021
- id: step-12p0V-2
  voltage_V: 11.9998
  tau_s: 0.0300006
  tau_std_s: 1.56671e-06
  steady_speed_rad_per_s: 170.0
  delay_s: 0.000170838
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000434792
- id: step-14p0V-1
  voltage_V: 13.9997
  tau_s: 0.0300015
  tau_std_s: 1.33595e-06
  steady_speed_rad_per_s: 200.0
  delay_s: 6.9185e-05
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000439397
- id: step-14p0V-2
  voltage_V: 13.9986
  tau_s: 0.0300047
  tau_std_s: 1.33606e-06
  steady_speed_rad_per_s: 200.001
  delay_s: 0.00011957
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000452116
- id: step-16p0V-1
  voltage_V: 15.9979
  tau_s: 0.0299974
  tau_std_s: 1.20322e-06
  steady_speed_rad_per_s: 230.0
  delay_s: 0.000387458
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00045589
- id: step-16p0V-2
  voltage_V: 15.9997
  tau_s: 0.0299949
  tau_std_s: 1.20228e-06
  steady_speed_rad_per_s: 230.0
  delay_s: -0.000130965
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000456572
- id: step-18p0V-1
  voltage_V: 17.9977
  tau_s: 0.0299952
  tau_std_s: 1.17475e-06
  steady_speed_rad_per_s: 259.999
  delay_s: -0.000467596
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00042714
- id: step-18p0V-2
  voltage_V: 17.9998
  tau_s: 0.0299951
  tau_std_s: 1.17506e-06
  steady_speed_rad_per_s: 260.0
  delay_s: -0.000468852
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000456893
- id: step-20p0V-1
  voltage_V: 19.9991
  tau_s: 0.0300002
  tau_std_s: 1.2447e-06
  steady_speed_rad_per_s: 290.001
  delay_s: 0.000212841
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000457432
- id: step-20p0V-2
  voltage_V: 19.999
  tau_s: 0.0300024
  tau_std_s: 1.24442e-06
  steady_speed_rad_per_s: 290.001
  delay_s: 2.05282e-05
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000496773
evidence:
  speed_line_V0:
    value: 0.645143
    unit: V
  torque_arm_intercept:
    value: 0.0199976
    unit: N_m
    std: 0.00019179
  breakaway_current:
  - id: breakaway-1
    value: 0.334089
    unit: A
    std: 0.000555574
  - id: breakaway-2
    value: 0.3327
    unit: A
    std: 0.000550739
  - id: breakaway-3
    value: 0.331831
    unit: A
    std: 0.00058033
  generator_offset:
    value: -0.000102274
    unit: V
    std: 0.000332434
checks:
- name: kt_equals_kg
  passed: true
  message: kt = 0.06002 N m/A and kg = 0.06 V s/rad differ by 0.0 % (equal in SI units for a PM motor;
    limit 5 % or 3 sigma)
- name: arm_intercept_equals_breakaway
  passed: true
  message: 'torque-arm intercept 0.02 N m vs break-away friction 0.01998 N m: 0.1 % apart (limit 25 %
    or 3 sigma)'
- name: speed_line_intercept_equals_breakaway
  passed: true
  message: 'speed line starts at 0.645 V, i.e. friction kt V0/R = 0.01936 N m, vs break-away 0.01998 N
    m: 3.1 % apart (limit 25 %)'
- name: step_speeds_follow_K
  passed: true
  message: 'steady speeds of the steps vs the speed line: worst -1.5 % at 2 V (''step-02p0V-1''; limit
    3 %)'
- name: viscous_friction_positive
  passed: true
  message: '1/K - kg = 0.006755 V s/rad gives b = 0.0002027 N m s/rad (must be > 0: otherwise K and kg
    disagree)'
warnings:
- 'drive current limit detected at 5 A (+- 0.00031): 12 of 20 steps start with a ramp (V/R above the limit);
  modelled in their fits (F = 1.84e+07)'
notes: []
source:
  set: steerid-example-gcart-like
  manifest: recordings/example/manifest.yaml
