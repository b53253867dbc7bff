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
    value: 0.0299998
    unit: s
    std: 1.47109e-06
    spread: 6.57893e-06
    trials: 20
  Jm:
    value: 6.01061e-05
    unit: kg_m2
    std: 1.04221e-07
  R:
    value: 2.0
    unit: ohm
drive:
  delay:
    value: 8.41101e-06
    unit: s
    std: 7.21051e-05
  delay_modelled: false
  current_limit:
    value: 4.99634
    unit: A
    std: 0.000307829
extensions:
- name: current-limit
  parameters:
    current_limit: 4.99634
steps:
- id: step-02p0V-1
  voltage_V: 2.00015
  tau_s: 0.0300218
  tau_std_s: 1.74465e-05
  steady_speed_rad_per_s: 20.0002
  delay_s: -1.23815e-05
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000428417
- id: step-02p0V-2
  voltage_V: 1.99889
  tau_s: 0.0299878
  tau_std_s: 1.67237e-05
  steady_speed_rad_per_s: 19.9996
  delay_s: 0.000412841
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000416551
- id: step-04p0V-1
  voltage_V: 3.99769
  tau_s: 0.0299909
  tau_std_s: 7.4033e-06
  steady_speed_rad_per_s: 49.9994
  delay_s: -0.000293601
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000450269
- id: step-04p0V-2
  voltage_V: 3.99986
  tau_s: 0.0300002
  tau_std_s: 7.41477e-06
  steady_speed_rad_per_s: 50.0005
  delay_s: -0.000420265
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000449068
- id: step-06p0V-1
  voltage_V: 5.99959
  tau_s: 0.0299985
  tau_std_s: 4.65402e-06
  steady_speed_rad_per_s: 79.9996
  delay_s: -0.00028726
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000452984
- id: step-06p0V-2
  voltage_V: 6.00093
  tau_s: 0.0300025
  tau_std_s: 4.34263e-06
  steady_speed_rad_per_s: 79.9999
  delay_s: 0.000403078
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000432512
- id: step-08p0V-1
  voltage_V: 8.0008
  tau_s: 0.0299994
  tau_std_s: 3.24097e-06
  steady_speed_rad_per_s: 110.0
  delay_s: 0.000492956
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000445173
- id: step-08p0V-2
  voltage_V: 8.00026
  tau_s: 0.0300062
  tau_std_s: 3.3191e-06
  steady_speed_rad_per_s: 110.0
  delay_s: -0.000306811
  determines_tau: true
  current_limited: false
  rms_position_error_rad: 0.000443907
- id: step-10p0V-1
  voltage_V: 10.0016
  tau_s: 0.0300034
  tau_std_s: 2.54819e-06
  steady_speed_rad_per_s: 140.001
  delay_s: 0.000238011
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000441701
- id: step-10p0V-2
  voltage_V: 9.99827
  tau_s: 0.0299967
  tau_std_s: 2.63015e-06
  steady_speed_rad_per_s: 139.999
  delay_s: -0.000395756
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00044638
- id: step-12p0V-1
  voltage_V: 12.0
  tau_s: 0.0300002
  tau_std_s: 2.07268e-06
  steady_speed_rad_per_s: 170.0
  delay_s: -0.000219561
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000435819
- id: step-12p0V-2
  voltage_V: 11.9998
  tau_s: 0.0300022
  tau_std_s: 2.03973e-06
  steady_speed_rad_per_s: 170.0
  delay_s: 0.000167809
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000433914
- id: step-14p0V-1
  voltage_V: 13.9997
  tau_s: 0.0299987
  tau_std_s: 1.7126e-06
  steady_speed_rad_per_s: 200.0
  delay_s: 7.27833e-05
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000435949
- id: step-14p0V-2
  voltage_V: 13.9986
  tau_s: 0.0299992
  tau_std_s: 1.71811e-06
  steady_speed_rad_per_s: 200.0
  delay_s: 0.000127612
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00043797
- id: step-16p0V-1
  voltage_V: 15.9979
  tau_s: 0.0300014
  tau_std_s: 1.47221e-06
  steady_speed_rad_per_s: 230.0
  delay_s: 0.000379516
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000444113
- id: step-16p0V-2
  voltage_V: 15.9997
  tau_s: 0.0299985
  tau_std_s: 1.50187e-06
  steady_speed_rad_per_s: 230.0
  delay_s: -0.000138338
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000447575
- id: step-18p0V-1
  voltage_V: 17.9977
  tau_s: 0.0299977
  tau_std_s: 1.22639e-06
  steady_speed_rad_per_s: 259.999
  delay_s: -0.000473296
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000422436
- id: step-18p0V-2
  voltage_V: 17.9998
  tau_s: 0.0299976
  tau_std_s: 1.31229e-06
  steady_speed_rad_per_s: 260.0
  delay_s: -0.000474756
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00045204
- id: step-20p0V-1
  voltage_V: 19.9991
  tau_s: 0.0299967
  tau_std_s: 1.10391e-06
  steady_speed_rad_per_s: 290.0
  delay_s: 0.000216945
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.000447205
- id: step-20p0V-2
  voltage_V: 19.999
  tau_s: 0.0299963
  tau_std_s: 1.15551e-06
  steady_speed_rad_per_s: 290.0
  delay_s: 2.92035e-05
  determines_tau: true
  current_limited: true
  rms_position_error_rad: 0.00046624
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
