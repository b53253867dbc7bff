# steerid 0.1.0 tune-pid --model tests/reference_outputs/example-diagnosis.yaml
pid:
  kp: 3.30251
  ki: 1.05131
  kd: 0.563025
  rate_hz: 20.0
  derivative_filter_s: 0.0
  anti_windup: conditional
  derivative: error
metrics:
  rise_time_s: 0.938309
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 873.581
  steady_state_error_rad: 0.501549
  index: 3983.58
  steady_state_error_counts: 326.959
  within_tolerance: false
  steady_state_tolerance_rad: 0.00460194
  definition: 'MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the peak error,
    overshoot in % of the move), worst move reported; steady-state error: what the encoder reads at the
    end of each hold, worst move'
  steps:
  - rise_time_s: 0.633369
    overshoot_pct: 0.0
    settling_time_s: 1.05004
    steady_state_error_rad: 0.0801494
  - rise_time_s: 0.938309
    overshoot_pct: 0.0
    settling_time_s: 1.55827
    steady_state_error_rad: 0.493823
  - rise_time_s: 0.737418
    overshoot_pct: 0.0
    settling_time_s: 1.25044
    steady_state_error_rad: 0.242137
  - rise_time_s: 0.924237
    overshoot_pct: 0.0
    settling_time_s: null
    steady_state_error_rad: 0.42865
margins:
  gain_margin_dB: 11.8858
  phase_margin_deg: 45.0038
  peak_sensitivity: 1.63108
  crossover_rad_per_s: 10.022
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
    steady_state_error_rad: 0.526218
    index: 4071.49
    steady_state_error_counts: 343.041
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
  evaluations: 395
  iterations: 156
  message: Optimization terminated successfully.
baseline:
  rise_time_s: 0.926913
  overshoot_pct: 44.4039
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 216.359
  steady_state_error_rad: 0.948021
  index: 4219.0
  steady_state_error_counts: 618.014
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
    rise_time_s: -1.22946
    overshoot_pct: 100.0
    steady_state_error_rad: 47.0951
    index: 5.58
  model_vs_recorded:
    experiment: closed-loop
    fit_pct: 99.9863
    rms_rad: 0.00295115
robustness:
- plant: model
  holds: true
  margins:
    gain_margin_dB: 11.8858
    phase_margin_deg: 45.0038
    peak_sensitivity: 1.63108
    crossover_rad_per_s: 10.022
    stable: true
  rise_time_s: 0.938309
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 873.581
  steady_state_error_rad: 0.501549
  index: 3983.58
  steady_state_error_counts: 326.959
  within_tolerance: false
- plant: inertia 80%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 10.0915
    phase_margin_deg: 42.9204
    peak_sensitivity: 1.79249
    crossover_rad_per_s: 11.9864
    stable: true
  rise_time_s: 0.794539
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 874.149
  steady_state_error_rad: 0.314404
  index: 3424.8
  steady_state_error_counts: 204.959
  within_tolerance: false
- plant: inertia 80%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 10.2607
    phase_margin_deg: 45.2918
    peak_sensitivity: 1.75235
    crossover_rad_per_s: 11.9065
    stable: true
  rise_time_s: 1.20565
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 873.07
  steady_state_error_rad: 0.532229
  index: 3922.04
  steady_state_error_counts: 346.959
  within_tolerance: false
- plant: inertia 120%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 13.2553
    phase_margin_deg: 43.649
    peak_sensitivity: 1.56933
    crossover_rad_per_s: 8.73043
    stable: true
  rise_time_s: 0.910616
  overshoot_pct: 3.7501
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 877.989
  steady_state_error_rad: 0.892798
  index: 4180.33
  steady_state_error_counts: 582.014
  within_tolerance: false
- plant: inertia 120%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 13.3722
    phase_margin_deg: 45.7572
    peak_sensitivity: 1.53885
    crossover_rad_per_s: 8.68317
    stable: true
  rise_time_s: 1.09872
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 873.651
  steady_state_error_rad: 0.645744
  index: 4567.4
  steady_state_error_counts: 420.959
  within_tolerance: false
- plant: base model (no extensions)
  holds: true
  margins:
    gain_margin_dB: 11.8858
    phase_margin_deg: 45.0038
    peak_sensitivity: 1.63108
    crossover_rad_per_s: 10.022
    stable: true
  rise_time_s: 1.3851
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 873.572
  steady_state_error_rad: 0.498544
  index: 2360.42
  steady_state_error_counts: 325.0
  within_tolerance: false
- plant: 1 more sample of dead time
  holds: true
  margins:
    gain_margin_dB: 3.12548
    phase_margin_deg: 16.2931
    peak_sensitivity: 4.59575
    crossover_rad_per_s: 10.022
    stable: true
  rise_time_s: 0.92943
  overshoot_pct: 4.64449
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 879.023
  steady_state_error_rad: 0.990972
  index: 4482.03
  steady_state_error_counts: 646.014
  within_tolerance: false
notes:
- 'the original controller misses the margins on the model: gain margin 23 dB, phase margin 24.9 deg,
  Ms 2.39'
