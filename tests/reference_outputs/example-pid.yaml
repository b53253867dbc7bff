# steerid 0.1.0 tune-pid --model tests/reference_outputs/example-diagnosis.yaml
pid:
  kp: 3.49241
  ki: 1.51622
  kd: 0.707237
  rate_hz: 20.0
  derivative_filter_s: 0.0
  anti_windup: conditional
  derivative: error
  setpoint_weight: 1.0
  friction_compensation_V: 0.0
  deadband_rad: 0.0
  form: textbook PID (docs/recordings.md)
metrics:
  rise_time_s: 0.958606
  overshoot_pct: 0.820027
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1060.27
  steady_state_error_rad: 0.245499
  index: 4046.12
  saturated_s: 2.7
  steady_state_error_counts: 160.041
  within_tolerance: false
  steady_state_tolerance_rad: 0.00460194
  definition: 'MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the peak error,
    overshoot in % of the move), worst move reported; steady-state error: the largest the encoder reads
    over the last 0.25 s of each hold, worst move; within_tolerance: on the model and every perturbed
    plant'
  steps:
  - rise_time_s: 0.66631
    overshoot_pct: 0.820027
    settling_time_s: 1.16239
    steady_state_error_rad: 0.246002
  - rise_time_s: 0.958606
    overshoot_pct: 0.0
    settling_time_s: 1.63511
    steady_state_error_rad: 0.00489798
  - rise_time_s: 0.783075
    overshoot_pct: 0.0
    settling_time_s: 1.44831
    steady_state_error_rad: 0.0763043
  - rise_time_s: 0.694981
    overshoot_pct: 0.0
    settling_time_s: null
    steady_state_error_rad: 0.201767
saturation:
  voltage_limit_V: 24.0
  peak_demand_V: 1060.27
  saturated_s: 2.7
  saturates: true
  note: the drive clamps the demand; every metric is the clamped loop's, as simulated
margins:
  gain_margin_dB: 10.2821
  phase_margin_deg: 45.2137
  peak_sensitivity: 1.74722
  crossover_rad_per_s: 11.7129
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
  kp: 3.06531
  ki: 3.35525
  kd: 0.688745
  margins:
    gain_margin_dB: 10.6804
    phase_margin_deg: 47.1876
    peak_sensitivity: 1.69169
    crossover_rad_per_s: 11.1023
    stable: true
  metrics:
    rise_time_s: 0.939298
    overshoot_pct: 13.2931
    settling_time_s: null
    peak_voltage_V: 24.0
    peak_demand_V: 1023.81
    steady_state_error_rad: 0.802334
    index: 4071.31
    saturated_s: 2.7
    steady_state_error_counts: 523.041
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
  evaluations: 305
  iterations: 106
  message: Optimization terminated successfully.
baseline:
  rise_time_s: 0.926908
  overshoot_pct: 44.4041
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 216.353
  steady_state_error_rad: 1.11216
  index: 4218.87
  saturated_s: 2.55
  steady_state_error_counts: 725.014
  within_tolerance: false
  kp: 1.5
  ki: 1.0
  kd: 0.1
  rate_hz: 20.0
  margins:
    gain_margin_dB: 22.9835
    phase_margin_deg: 24.9069
    peak_sensitivity: 2.39482
    crossover_rad_per_s: 4.62674
    stable: true
  improvement_pct:
    rise_time_s: -3.41979
    overshoot_pct: 98.1533
    steady_state_error_rad: 77.9258
    index: 4.09457
  model_vs_recorded:
    experiment: closed-loop
    fit_pct: 99.9865
    rms_rad: 0.00291268
robustness:
- plant: model
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 10.2821
    phase_margin_deg: 45.2137
    peak_sensitivity: 1.74722
    crossover_rad_per_s: 11.7129
    stable: true
  rise_time_s: 0.958606
  overshoot_pct: 0.820027
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1060.27
  steady_state_error_rad: 0.245499
  index: 4046.12
  saturated_s: 2.7
  steady_state_error_counts: 160.041
  within_tolerance: false
- plant: inertia 80%, friction 80%
  stable: true
  margins_met: false
  meets_constraints: false
  margins:
    gain_margin_dB: 8.48476
    phase_margin_deg: 41.2186
    peak_sensitivity: 1.98324
    crossover_rad_per_s: 14.1234
    stable: true
  rise_time_s: 0.822586
  overshoot_pct: 1.19464
  settling_time_s: 3.10113
  peak_voltage_V: 24.0
  peak_demand_V: 1061.21
  steady_state_error_rad: 0.35748
  index: 3495.95
  saturated_s: 2.25
  steady_state_error_counts: 233.041
  within_tolerance: false
- plant: inertia 80%, friction 120%
  stable: true
  margins_met: false
  meets_constraints: false
  margins:
    gain_margin_dB: 8.64791
    phase_margin_deg: 43.2818
    peak_sensitivity: 1.93921
    crossover_rad_per_s: 14.053
    stable: true
  rise_time_s: 1.01574
  overshoot_pct: 0.504144
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1059.36
  steady_state_error_rad: 0.312932
  index: 3974.96
  saturated_s: 2.75
  steady_state_error_counts: 204.0
  within_tolerance: false
- plant: inertia 120%, friction 80%
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 11.6582
    phase_margin_deg: 45.4477
    peak_sensitivity: 1.63583
    crossover_rad_per_s: 10.0967
    stable: true
  rise_time_s: 0.923657
  overshoot_pct: 1.20646
  settling_time_s: 2.76499
  peak_voltage_V: 24.0
  peak_demand_V: 1061.36
  steady_state_error_rad: 0.360548
  index: 4112.58
  saturated_s: 2.7
  steady_state_error_counts: 235.041
  within_tolerance: false
- plant: inertia 120%, friction 120%
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 11.7706
    phase_margin_deg: 47.3126
    peak_sensitivity: 1.61186
    crossover_rad_per_s: 10.0526
    stable: true
  rise_time_s: 1.11336
  overshoot_pct: 0.594704
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1059.51
  steady_state_error_rad: 0.266913
  index: 4644.63
  saturated_s: 3.15
  steady_state_error_counts: 174.0
  within_tolerance: false
- plant: base model (no extensions)
  stable: true
  margins_met: true
  meets_constraints: false
  margins:
    gain_margin_dB: 10.2821
    phase_margin_deg: 45.2137
    peak_sensitivity: 1.74722
    crossover_rad_per_s: 11.7129
    stable: true
  rise_time_s: 0.845171
  overshoot_pct: 1.84337
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1061.68
  steady_state_error_rad: 0.552295
  index: 2423.06
  saturated_s: 1.4
  steady_state_error_counts: 360.041
  within_tolerance: false
- plant: 1 more sample of dead time
  stable: true
  margins_met: false
  meets_constraints: false
  margins:
    gain_margin_dB: 1.83462
    phase_margin_deg: 11.6588
    peak_sensitivity: 6.99758
    crossover_rad_per_s: 11.7129
    stable: true
  rise_time_s: 0.930791
  overshoot_pct: 0.646356
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 1060.48
  steady_state_error_rad: 0.273049
  index: 4354.8
  saturated_s: 2.9
  steady_state_error_counts: 178.0
  within_tolerance: false
notes:
- 'no gains of the textbook PID reach the steady-state tolerance 0.0046 rad (3 counts): Coulomb friction
  of 3.33 V break-away (the model''s) stops the axis short, leaving up to 0.552 rad (360 counts) on the
  plant with base model (no extensions) at the end of a hold; the best gains are written with within_tolerance:
  false; consider a longer hold, a friction compensation or a form with the integral finishing faster
  (tune.yaml controller: friction_compensation_V: auto)'
- 'the controller saturates the drive: it asks for up to 1.06e+03 V for a 24 V limit, clamped for 2.7
  s of the 16 s scenario (simulated: the metrics are what the clamped drive gives)'
- stable but short of the margins on inertia 80%, friction 80% (8.48 dB, 41.2 deg, Ms 1.98); inertia 80%,
  friction 120% (8.65 dB, 43.3 deg, Ms 1.94); 1 more sample of dead time (1.83 dB, 11.7 deg, Ms 7)
- 'the original controller misses the margins on the model: gain margin 23 dB, phase margin 24.9 deg,
  Ms 2.39'
