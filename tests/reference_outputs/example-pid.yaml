# steerid 0.1.0 tune-pid --model /tmp/ref15/out/diagnosis.yaml
pid:
  kp: 3.25656
  ki: 1.05251
  kd: 0.548577
  rate_hz: 20.0
  derivative_filter_s: 0.0
  anti_windup: conditional
  derivative: error
metrics:
  rise_time_s: 0.965884
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 853.482
  steady_state_error_rad: 0.506151
  index: 3981.88
  steady_state_error_counts: 329.959
  within_tolerance: false
  steady_state_tolerance_rad: 0.00460194
  definition: 'MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the peak error,
    overshoot in % of the move), worst move reported; steady-state error: what the encoder reads at the
    end of each hold, worst move'
  steps:
  - rise_time_s: 0.631607
    overshoot_pct: 0.0
    settling_time_s: 1.03713
    steady_state_error_rad: 0.0920087
  - rise_time_s: 0.937127
    overshoot_pct: 0.0
    settling_time_s: 1.53216
    steady_state_error_rad: 0.498749
  - rise_time_s: 0.735887
    overshoot_pct: 0.0
    settling_time_s: 1.23002
    steady_state_error_rad: 0.249296
  - rise_time_s: 0.965884
    overshoot_pct: 0.0
    settling_time_s: null
    steady_state_error_rad: 0.429344
margins:
  gain_margin_dB: 12.0819
  phase_margin_deg: 45.0027
  peak_sensitivity: 1.61898
  crossover_rad_per_s: 9.8366
  stable: true
  definition: 'the loop linearised about the sliding regime: discrete PID, held output, exact dead time;
    MATLAB margin conventions, Ms = max |1/(1+L)|'
constraints:
  gain_margin_dB: 6.0
  phase_margin_deg: 45.0
  peak_sensitivity: 2.0
  max_overshoot_pct: 20.0
  reach_pct: 5.0
  tolerance_rad: 0.00460194
  perturbation: 0.2
  extra_delay_samples: 1.0
  met: true
reference_design:
  rule: SIMC, integrating process with lag
  tau_c_s: 0.0746496
  theta_s: 0.025
  meets_margins: true
  kp: 3.06531
  ki: 3.35525
  kd: 0.688742
  margins:
    gain_margin_dB: 10.6804
    phase_margin_deg: 47.1876
    peak_sensitivity: 1.69169
    crossover_rad_per_s: 11.1023
    stable: true
  metrics:
    rise_time_s: 0.939259
    overshoot_pct: 13.2839
    settling_time_s: null
    peak_voltage_V: 24.0
    peak_demand_V: 1023.83
    steady_state_error_rad: 0.527752
    index: 4071.92
    steady_state_error_counts: 344.041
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
  evaluations: 383
  iterations: 148
  message: Optimization terminated successfully.
baseline:
  rise_time_s: 0.926912
  overshoot_pct: 44.4014
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 216.359
  steady_state_error_rad: 0.948021
  index: 4218.94
  steady_state_error_counts: 618.014
  within_tolerance: false
  kp: 1.5
  ki: 1.0
  kd: 0.1
  rate_hz: 20.0
  margins:
    gain_margin_dB: 22.9834
    phase_margin_deg: 24.907
    peak_sensitivity: 2.39482
    crossover_rad_per_s: 4.62675
    stable: true
  improvement_pct:
    rise_time_s: -4.20443
    overshoot_pct: 100.0
    steady_state_error_rad: 46.6097
    index: 5.61882
  model_vs_recorded:
    experiment: closed-loop
    fit_pct: 99.9862
    rms_rad: 0.00296622
robustness:
- plant: model
  holds: true
  margins:
    gain_margin_dB: 12.0819
    phase_margin_deg: 45.0027
    peak_sensitivity: 1.61898
    crossover_rad_per_s: 9.8366
    stable: true
  rise_time_s: 0.965884
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 853.482
  steady_state_error_rad: 0.506151
  index: 3981.88
  steady_state_error_counts: 329.959
  within_tolerance: false
- plant: inertia 80%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 10.2879
    phase_margin_deg: 43.113
    peak_sensitivity: 1.77301
    crossover_rad_per_s: 11.7543
    stable: true
  rise_time_s: 0.793097
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 854.038
  steady_state_error_rad: 0.32054
  index: 3423.48
  steady_state_error_counts: 208.959
  within_tolerance: false
- plant: inertia 80%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 10.4575
    phase_margin_deg: 45.5236
    peak_sensitivity: 1.73322
    crossover_rad_per_s: 11.6731
    stable: true
  rise_time_s: 1.24391
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 852.978
  steady_state_error_rad: 0.536831
  index: 3920.89
  steady_state_error_counts: 349.959
  within_tolerance: false
- plant: inertia 120%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 13.451
    phase_margin_deg: 43.4846
    peak_sensitivity: 1.56304
    crossover_rad_per_s: 8.57819
    stable: true
  rise_time_s: 0.910952
  overshoot_pct: 4.00338
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 858.482
  steady_state_error_rad: 0.849846
  index: 4193.48
  steady_state_error_counts: 554.014
  within_tolerance: false
- plant: inertia 120%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 13.5682
    phase_margin_deg: 45.6244
    peak_sensitivity: 1.5315
    crossover_rad_per_s: 8.53048
    stable: true
  rise_time_s: 1.09846
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 853.96
  steady_state_error_rad: 0.542967
  index: 4578.22
  steady_state_error_counts: 353.959
  within_tolerance: false
- plant: base model (no extensions)
  holds: true
  margins:
    gain_margin_dB: 12.0819
    phase_margin_deg: 45.0027
    peak_sensitivity: 1.61898
    crossover_rad_per_s: 9.8366
    stable: true
  rise_time_s: 1.41379
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 853.519
  steady_state_error_rad: 0.498544
  index: 2358.48
  steady_state_error_counts: 325.0
  within_tolerance: false
- plant: 1 more sample of dead time
  holds: true
  margins:
    gain_margin_dB: 3.29587
    phase_margin_deg: 16.8231
    peak_sensitivity: 4.41408
    crossover_rad_per_s: 9.8366
    stable: true
  rise_time_s: 0.930028
  overshoot_pct: 4.88688
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 859.456
  steady_state_error_rad: 0.946487
  index: 4494.33
  steady_state_error_counts: 617.014
  within_tolerance: false
notes:
- 'the original controller misses the margins on the model: gain margin 23 dB, phase margin 24.9 deg,
  Ms 2.39'
