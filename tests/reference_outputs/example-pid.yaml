# steerid 0.1.0 tune-pid --model tests/reference_outputs/example-diagnosis.yaml
pid:
  kp: 3.49574
  ki: 1.51537
  kd: 0.707998
  rate_hz: 20.0
  derivative_filter_s: 0.0
  anti_windup: conditional
  derivative: error
  setpoint_weight: 1.0
  friction_compensation_V: 0.0
  deadband_rad: 0.0
  form: textbook PID (docs/recordings.md)
metrics:
  rise_time_s: 0.958627
  overshoot_pct: 0.818096
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1061.37
  steady_state_error_rad: 0.243965
  index: 4045.98
  saturated_s: 2.7
  steady_state_error_counts: 159.041
  within_tolerance: false
  steady_state_tolerance_rad: 0.00460194
  definition: 'MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the peak error,
    overshoot in % of the move), worst move reported; steady-state error: the largest the encoder reads
    over the last 0.25 s of each hold, worst move; within_tolerance: on the model and every perturbed
    plant'
  steps:
  - rise_time_s: 0.666409
    overshoot_pct: 0.818096
    settling_time_s: 1.16289
    steady_state_error_rad: 0.245423
  - rise_time_s: 0.958627
    overshoot_pct: 0.0
    settling_time_s: 1.63566
    steady_state_error_rad: 0.00594409
  - rise_time_s: 0.783114
    overshoot_pct: 0.0
    settling_time_s: 1.44821
    steady_state_error_rad: 0.0762819
  - rise_time_s: 0.694828
    overshoot_pct: 0.0
    settling_time_s: null
    steady_state_error_rad: 0.201633
saturation:
  voltage_limit_V: 24.0
  peak_demand_V: 1061.37
  saturated_s: 2.7
  saturates: true
  note: the drive clamps the demand; every metric is the clamped loop's, as simulated
margins:
  gain_margin_dB: 10.273
  phase_margin_deg: 45.1961
  peak_sensitivity: 1.7482
  crossover_rad_per_s: 11.7238
  stable: true
  definition: 'the loop linearised about the sliding regime: discrete PID, held output, exact dead time;
    MATLAB margin conventions, Ms = max |1/(1+L)|'
constraints:
  gain_margin_dB: 6.0
  phase_margin_deg: 45.0
  peak_sensitivity: 2.0
  max_overshoot_pct: 20.0
  reach_pct: 50.0
  tolerance_rad: 0.00460194
  tolerance_hard: false
  perturbation: 0.2
  extra_delay_samples: 1.0
  met: true
  tolerance_met: false
reference_design:
  rule: SIMC, integrating process with lag
  tau_c_s: 0.0746496
  theta_s: 0.025
  meets_margins: true
  kp: 3.06532
  ki: 3.35525
  kd: 0.688746
  margins:
    gain_margin_dB: 10.6804
    phase_margin_deg: 47.1876
    peak_sensitivity: 1.69169
    crossover_rad_per_s: 11.1023
    stable: true
  metrics:
    rise_time_s: 0.939318
    overshoot_pct: 13.304
    settling_time_s: null
    peak_voltage_V: 24.0
    peak_demand_V: 1023.82
    steady_state_error_rad: 0.8008
    index: 4071.49
    saturated_s: 2.7
    steady_state_error_counts: 522.041
    within_tolerance: false
weights:
  Q: 1.0
  R: 0.0625
  R_rule: 'auto: 0.01 Q (largest move / voltage limit)^2 (Bryson''s rule scaled)'
scenario:
  source: closed-loop
  targets:
  - - 0.0
    - 0.0
  - - 0.5
    - 30.0
  - - 4.5
    - -30.0
  - - 8.5
    - 10.0
  - - 12.5
    - 0.0
  duration_s: 16.0
  start_rad: 0.00076699
  voltage_limit_V: 24.0
optimiser:
  method: Nelder-Mead, fminsearch defaults (5 % simplex, TolX = TolFun = 1e-4, 200 n iterations and evaluations),
    constraints as a penalty above any index
  start: scan around the SIMC design
  evaluations: 331
  iterations: 121
  message: Optimization terminated successfully.
baseline:
  rise_time_s: 0.926913
  overshoot_pct: 44.4039
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 216.359
  steady_state_error_rad: 1.11369
  index: 4219.0
  saturated_s: 2.55
  steady_state_error_counts: 726.014
  within_tolerance: false
  kp: 1.5
  ki: 1.0
  kd: 0.1
  rate_hz: 20.0
  margins:
    gain_margin_dB: 22.9835
    phase_margin_deg: 24.9069
    peak_sensitivity: 2.39483
    crossover_rad_per_s: 4.62674
    stable: true
  improvement_pct:
    rise_time_s: -3.42138
    overshoot_pct: 98.1576
    steady_state_error_rad: 78.094
    index: 4.10083
  model_vs_recorded:
    experiment: closed-loop
    fit_pct: 99.9863
    rms_rad: 0.00295115
robustness:
- plant: model
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 10.273
    phase_margin_deg: 45.1961
    peak_sensitivity: 1.7482
    crossover_rad_per_s: 11.7238
    stable: true
  rise_time_s: 0.958627
  overshoot_pct: 0.818096
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1061.37
  steady_state_error_rad: 0.243965
  index: 4045.98
  saturated_s: 2.7
  steady_state_error_counts: 159.041
  within_tolerance: false
- plant: inertia 80%, friction 80%
  stable: true
  margins_met: false
  meets_constraints: false
  margins:
    gain_margin_dB: 8.47573
    phase_margin_deg: 41.1921
    peak_sensitivity: 1.98473
    crossover_rad_per_s: 14.1365
    stable: true
  rise_time_s: 0.822567
  overshoot_pct: 1.19552
  settling_time_s: 3.10441
  peak_voltage_V: 24.0
  peak_demand_V: 1062.32
  steady_state_error_rad: 0.35748
  index: 3495.91
  saturated_s: 2.25
  steady_state_error_counts: 233.041
  within_tolerance: false
- plant: inertia 80%, friction 120%
  stable: true
  margins_met: false
  meets_constraints: false
  margins:
    gain_margin_dB: 8.63887
    phase_margin_deg: 43.2536
    peak_sensitivity: 1.94064
    crossover_rad_per_s: 14.0662
    stable: true
  rise_time_s: 1.01575
  overshoot_pct: 0.501071
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1060.46
  steady_state_error_rad: 0.314466
  index: 3974.83
  saturated_s: 2.75
  steady_state_error_counts: 205.0
  within_tolerance: false
- plant: inertia 120%, friction 80%
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 11.6492
    phase_margin_deg: 45.4383
    peak_sensitivity: 1.63655
    crossover_rad_per_s: 10.1059
    stable: true
  rise_time_s: 0.923665
  overshoot_pct: 1.20473
  settling_time_s: 2.76087
  peak_voltage_V: 24.0
  peak_demand_V: 1062.47
  steady_state_error_rad: 0.360548
  index: 4112.37
  saturated_s: 2.7
  steady_state_error_counts: 235.041
  within_tolerance: false
- plant: inertia 120%, friction 120%
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 11.7616
    phase_margin_deg: 47.3018
    peak_sensitivity: 1.61257
    crossover_rad_per_s: 10.0619
    stable: true
  rise_time_s: 1.11336
  overshoot_pct: 0.595422
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1060.62
  steady_state_error_rad: 0.266913
  index: 4644.69
  saturated_s: 3.15
  steady_state_error_counts: 174.0
  within_tolerance: false
- plant: base model (no extensions)
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 10.273
    phase_margin_deg: 45.1961
    peak_sensitivity: 1.7482
    crossover_rad_per_s: 11.7238
    stable: true
  rise_time_s: 0.844428
  overshoot_pct: 1.83992
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1062.78
  steady_state_error_rad: 0.550761
  index: 2422.95
  saturated_s: 1.4
  steady_state_error_counts: 359.041
  within_tolerance: false
- plant: 1 more sample of dead time
  stable: true
  margins_met: false
  meets_constraints: false
  margins:
    gain_margin_dB: 1.82577
    phase_margin_deg: 11.61
    peak_sensitivity: 7.02907
    crossover_rad_per_s: 11.7238
    stable: true
  rise_time_s: 0.930783
  overshoot_pct: 0.642902
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1061.58
  steady_state_error_rad: 0.273049
  index: 4354.57
  saturated_s: 2.9
  steady_state_error_counts: 178.0
  within_tolerance: false
notes:
- 'no gains of the textbook PID reach the steady-state tolerance 0.0046 rad (3 counts): Coulomb friction
  of 3.33 V break-away (the model''s) stops the axis short, leaving up to 0.551 rad (359 counts) on the
  plant with base model (no extensions) at the end of a hold; the best gains are written with within_tolerance:
  false; consider a longer hold, a friction compensation or a form with the integral finishing faster
  (tune.yaml controller: friction_compensation_V: auto)'
- 'the controller saturates the drive: it asks for up to 1.06e+03 V for a 24 V limit, clamped for 2.7
  s of the 16 s scenario (simulated: the metrics are what the clamped drive gives)'
- stable but short of the margins on inertia 80%, friction 80% (8.48 dB, 41.2 deg, Ms 1.98); inertia 80%,
  friction 120% (8.64 dB, 43.3 deg, Ms 1.94); 1 more sample of dead time (1.83 dB, 11.6 deg, Ms 7.03)
- 'the original controller misses the margins on the model: gain margin 23 dB, phase margin 24.9 deg,
  Ms 2.39'
