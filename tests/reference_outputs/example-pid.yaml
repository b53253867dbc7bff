# steerid 0.1.0 tune-pid --model tests/reference_outputs/example-diagnosis.yaml
pid:
  kp: 3.2664
  ki: 1.05029
  kd: 0.563434
  rate_hz: 20.0
  derivative_filter_s: 0.0
  anti_windup: conditional
  derivative: error
metrics:
  rise_time_s: 0.953405
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 871.9
  steady_state_error_rad: 0.496948
  index: 3984.08
  steady_state_error_counts: 323.959
  within_tolerance: false
  steady_state_tolerance_rad: 0.00460194
  definition: 'MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the peak error,
    overshoot in % of the move), worst move reported; steady-state error: what the encoder reads at the
    end of each hold, worst move'
  steps:
  - rise_time_s: 0.635476
    overshoot_pct: 0.0
    settling_time_s: 1.05864
    steady_state_error_rad: 0.0781791
  - rise_time_s: 0.939951
    overshoot_pct: 0.0
    settling_time_s: 1.58743
    steady_state_error_rad: 0.490181
  - rise_time_s: 0.739713
    overshoot_pct: 0.0
    settling_time_s: 1.2664
    steady_state_error_rad: 0.243117
  - rise_time_s: 0.953405
    overshoot_pct: 0.0
    settling_time_s: null
    steady_state_error_rad: 0.428623
margins:
  gain_margin_dB: 11.9075
  phase_margin_deg: 45.2725
  peak_sensitivity: 1.62646
  crossover_rad_per_s: 9.99808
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
  evaluations: 386
  iterations: 141
  message: Optimization terminated successfully.
baseline:
  rise_time_s: 0.926917
  overshoot_pct: 44.4032
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 216.359
  steady_state_error_rad: 0.948021
  index: 4218.98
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
    rise_time_s: -2.8577
    overshoot_pct: 100.0
    steady_state_error_rad: 47.5805
    index: 5.56778
  model_vs_recorded:
    experiment: closed-loop
    fit_pct: 99.9868
    rms_rad: 0.00284724
robustness:
- plant: model
  holds: true
  margins:
    gain_margin_dB: 11.9075
    phase_margin_deg: 45.2725
    peak_sensitivity: 1.62646
    crossover_rad_per_s: 9.99808
    stable: true
  rise_time_s: 0.953405
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 871.9
  steady_state_error_rad: 0.496948
  index: 3984.08
  steady_state_error_counts: 323.959
  within_tolerance: false
- plant: inertia 80%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 10.1129
    phase_margin_deg: 43.1705
    peak_sensitivity: 1.78736
    crossover_rad_per_s: 11.963
    stable: true
  rise_time_s: 0.796686
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 872.451
  steady_state_error_rad: 0.326738
  index: 3425.45
  steady_state_error_counts: 213.0
  within_tolerance: false
- plant: inertia 80%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 10.2817
    phase_margin_deg: 45.5474
    peak_sensitivity: 1.74778
    crossover_rad_per_s: 11.8828
    stable: true
  rise_time_s: 1.23446
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 871.393
  steady_state_error_rad: 0.530695
  index: 3922.4
  steady_state_error_counts: 345.959
  within_tolerance: false
- plant: inertia 120%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 13.2776
    phase_margin_deg: 43.9225
    peak_sensitivity: 1.56404
    crossover_rad_per_s: 8.7066
    stable: true
  rise_time_s: 0.911268
  overshoot_pct: 3.42212
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 876.025
  steady_state_error_rad: 0.949555
  index: 4174.82
  steady_state_error_counts: 619.014
  within_tolerance: false
- plant: inertia 120%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 13.3941
    phase_margin_deg: 46.0367
    peak_sensitivity: 1.53422
    crossover_rad_per_s: 8.65904
    stable: true
  rise_time_s: 1.20196
  overshoot_pct: 0.0906335
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 872.465
  steady_state_error_rad: 0.638074
  index: 4592.26
  steady_state_error_counts: 415.959
  within_tolerance: false
- plant: base model (no extensions)
  holds: true
  margins:
    gain_margin_dB: 11.9075
    phase_margin_deg: 45.2725
    peak_sensitivity: 1.62646
    crossover_rad_per_s: 9.99808
    stable: true
  rise_time_s: 1.40982
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 871.916
  steady_state_error_rad: 0.498544
  index: 2361.19
  steady_state_error_counts: 325.0
  within_tolerance: false
- plant: 1 more sample of dead time
  holds: true
  margins:
    gain_margin_dB: 3.17168
    phase_margin_deg: 16.6303
    peak_sensitivity: 4.51752
    crossover_rad_per_s: 9.99808
    stable: true
  rise_time_s: 0.928892
  overshoot_pct: 4.39372
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 876.778
  steady_state_error_rad: 1.03699
  index: 4469.96
  steady_state_error_counts: 676.014
  within_tolerance: false
notes:
- 'the original controller misses the margins on the model: gain margin 23 dB, phase margin 24.9 deg,
  Ms 2.39'
