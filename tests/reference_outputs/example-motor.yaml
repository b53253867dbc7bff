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
    value: 0.0300014
    unit: s
    std: 2.06723e-06
    spread: 9.24492e-06
    trials: 20
  Jm:
    value: 6.01094e-05
    unit: kg_m2
    std: 1.04268e-07
  R:
    value: 2.0
    unit: ohm
drive:
  delay:
    value: 7.13494e-06
    unit: s
    std: 7.27648e-05
  delay_modelled: false
  current_limit:
    value: 4.99634
    unit: A
    std: 0.00030783
extensions:
- name: current-limit
  parameters:
    current_limit: 4.99634
steps:
- id: step-02p0V-1
  voltage_V: 2.00015
  tau_s: 0.0300175
  tau_std_s: 1.33167e-05
  steady_speed_rad_per_s: 20.0001
  delay_s: -5.54473e-06
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000428498
- id: step-02p0V-2
  voltage_V: 1.99889
  tau_s: 0.0299741
  tau_std_s: 1.33252e-05
  steady_speed_rad_per_s: 19.9995
  delay_s: 0.000434428
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000417443
- id: step-04p0V-1
  voltage_V: 3.99769
  tau_s: 0.030009
  tau_std_s: 5.32375e-06
  steady_speed_rad_per_s: 49.9999
  delay_s: -0.000322201
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000458312
- id: step-04p0V-2
  voltage_V: 3.99986
  tau_s: 0.0300141
  tau_std_s: 5.32266e-06
  steady_speed_rad_per_s: 50.0009
  delay_s: -0.000442322
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000453799
- id: step-06p0V-1
  voltage_V: 5.99959
  tau_s: 0.0299916
  tau_std_s: 3.32745e-06
  steady_speed_rad_per_s: 79.9994
  delay_s: -0.000276266
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.00045604
- id: step-06p0V-2
  voltage_V: 6.00093
  tau_s: 0.0300064
  tau_std_s: 3.33134e-06
  steady_speed_rad_per_s: 80.0
  delay_s: 0.000396835
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000433657
- id: step-08p0V-1
  voltage_V: 8.0008
  tau_s: 0.0300057
  tau_std_s: 2.42313e-06
  steady_speed_rad_per_s: 110.0
  delay_s: 0.000483
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000450565
- id: step-08p0V-2
  voltage_V: 8.00026
  tau_s: 0.0300104
  tau_std_s: 2.41991e-06
  steady_speed_rad_per_s: 110.001
  delay_s: -0.000313458
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000446055
- id: step-10p0V-1
  voltage_V: 10.0016
  tau_s: 0.030004
  tau_std_s: 1.90309e-06
  steady_speed_rad_per_s: 140.001
  delay_s: 0.000236949
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000441798
- id: step-10p0V-2
  voltage_V: 9.99827
  tau_s: 0.030003
  tau_std_s: 1.90104e-06
  steady_speed_rad_per_s: 140.0
  delay_s: -0.000405617
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000453846
- id: step-12p0V-1
  voltage_V: 12.0
  tau_s: 0.0300042
  tau_std_s: 1.56552e-06
  steady_speed_rad_per_s: 170.0
  delay_s: -0.000225968
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000440916
- id: step-12p0V-2
  voltage_V: 11.9998
  tau_s: 0.0300006
  tau_std_s: 1.56655e-06
  steady_speed_rad_per_s: 170.0
  delay_s: 0.000170483
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00043486
- id: step-14p0V-1
  voltage_V: 13.9997
  tau_s: 0.0300013
  tau_std_s: 1.33581e-06
  steady_speed_rad_per_s: 200.0
  delay_s: 6.85999e-05
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000439167
- id: step-14p0V-2
  voltage_V: 13.9986
  tau_s: 0.0300045
  tau_std_s: 1.33593e-06
  steady_speed_rad_per_s: 200.001
  delay_s: 0.000118992
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000451501
- id: step-16p0V-1
  voltage_V: 15.9979
  tau_s: 0.029997
  tau_std_s: 1.2031e-06
  steady_speed_rad_per_s: 230.0
  delay_s: 0.000386767
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000456837
- id: step-16p0V-2
  voltage_V: 15.9997
  tau_s: 0.0299945
  tau_std_s: 1.20216e-06
  steady_speed_rad_per_s: 229.999
  delay_s: -0.00013171
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000457555
- id: step-18p0V-1
  voltage_V: 17.9977
  tau_s: 0.029995
  tau_std_s: 1.17465e-06
  steady_speed_rad_per_s: 259.999
  delay_s: -0.000468768
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00042837
- id: step-18p0V-2
  voltage_V: 17.9998
  tau_s: 0.0299949
  tau_std_s: 1.17496e-06
  steady_speed_rad_per_s: 260.0
  delay_s: -0.000470052
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000458026
- id: step-20p0V-1
  voltage_V: 19.9991
  tau_s: 0.0299994
  tau_std_s: 1.24457e-06
  steady_speed_rad_per_s: 290.001
  delay_s: 0.000212127
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000455358
- id: step-20p0V-2
  voltage_V: 19.999
  tau_s: 0.0300015
  tau_std_s: 1.24429e-06
  steady_speed_rad_per_s: 290.001
  delay_s: 1.98146e-05
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000494778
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
