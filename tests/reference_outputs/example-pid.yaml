# steerid 0.1.0 tune-pid --model tests/reference_outputs/example-diagnosis.yaml
pid:
  kp: 3.20555
  ki: 1.045
  kd: 0.536323
  rate_hz: 20.0
  derivative_filter_s: 0.0
  anti_windup: conditional
  derivative: error
metrics:
  rise_time_s: 0.936411
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 835.719
  steady_state_error_rad: 0.512287
  index: 3977.61
  steady_state_error_counts: 333.959
  within_tolerance: false
  steady_state_tolerance_rad: 0.00460194
  definition: 'MATLAB stepinfo per move of the scenario (rise 10-90 %, settling to 2 % of the peak error,
    overshoot in % of the move), worst move reported; steady-state error: what the encoder reads at the
    end of each hold, worst move'
  steps:
  - rise_time_s: 0.630863
    overshoot_pct: 0.0
    settling_time_s: 1.03011
    steady_state_error_rad: 0.114821
  - rise_time_s: 0.936411
    overshoot_pct: 0.0
    settling_time_s: 1.51843
    steady_state_error_rad: 0.504949
  - rise_time_s: 0.735311
    overshoot_pct: 0.0
    settling_time_s: 1.21986
    steady_state_error_rad: 0.262551
  - rise_time_s: 0.534508
    overshoot_pct: 0.0
    settling_time_s: null
    steady_state_error_rad: 0.376369
margins:
  gain_margin_dB: 12.2612
  phase_margin_deg: 45.0759
  peak_sensitivity: 1.60744
  crossover_rad_per_s: 9.6708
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
  kd: 0.688745
  margins:
    gain_margin_dB: 10.6804
    phase_margin_deg: 47.1876
    peak_sensitivity: 1.69169
    crossover_rad_per_s: 11.1023
    stable: true
  metrics:
    rise_time_s: 0.939298
    overshoot_pct: 13.293
    settling_time_s: null
    peak_voltage_V: 24.0
    peak_demand_V: 1023.81
    steady_state_error_rad: 0.527752
    index: 4071.31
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
  evaluations: 358
  iterations: 146
  message: Optimization terminated successfully.
baseline:
  rise_time_s: 0.926913
  overshoot_pct: 44.4019
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 216.359
  steady_state_error_rad: 0.948021
  index: 4218.95
  steady_state_error_counts: 618.014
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
    rise_time_s: -1.02466
    overshoot_pct: 100.0
    steady_state_error_rad: 45.9624
    index: 5.72047
  model_vs_recorded:
    experiment: closed-loop
    fit_pct: 99.9863
    rms_rad: 0.00295618
robustness:
- plant: model
  holds: true
  margins:
    gain_margin_dB: 12.2612
    phase_margin_deg: 45.0759
    peak_sensitivity: 1.60744
    crossover_rad_per_s: 9.6708
    stable: true
  rise_time_s: 0.936411
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 835.719
  steady_state_error_rad: 0.512287
  index: 3977.61
  steady_state_error_counts: 333.959
  within_tolerance: false
- plant: inertia 80%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 10.4673
    phase_margin_deg: 43.3456
    peak_sensitivity: 1.7551
    crossover_rad_per_s: 11.5483
    stable: true
  rise_time_s: 0.792534
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 836.246
  steady_state_error_rad: 0.32821
  index: 3422.6
  steady_state_error_counts: 213.959
  within_tolerance: false
- plant: inertia 80%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 10.6372
    phase_margin_deg: 45.7926
    peak_sensitivity: 1.7157
    crossover_rad_per_s: 11.466
    stable: true
  rise_time_s: 1.29782
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 835.171
  steady_state_error_rad: 0.547569
  index: 3919.41
  steady_state_error_counts: 356.959
  within_tolerance: false
- plant: inertia 120%, friction 80%
  holds: true
  margins:
    gain_margin_dB: 13.6299
    phase_margin_deg: 43.4205
    peak_sensitivity: 1.55637
    crossover_rad_per_s: 8.44109
    stable: true
  rise_time_s: 0.911136
  overshoot_pct: 4.29522
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 841.098
  steady_state_error_rad: 0.832972
  index: 4203.19
  steady_state_error_counts: 543.014
  within_tolerance: false
- plant: inertia 120%, friction 120%
  holds: true
  margins:
    gain_margin_dB: 13.7474
    phase_margin_deg: 45.5901
    peak_sensitivity: 1.52403
    crossover_rad_per_s: 8.39285
    stable: true
  rise_time_s: 1.10081
  overshoot_pct: 0.539762
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 837.143
  steady_state_error_rad: 0.435651
  index: 4617.33
  steady_state_error_counts: 284.0
  within_tolerance: false
- plant: base model (no extensions)
  holds: true
  margins:
    gain_margin_dB: 12.2612
    phase_margin_deg: 45.0759
    peak_sensitivity: 1.60744
    crossover_rad_per_s: 9.6708
    stable: true
  rise_time_s: 1.44055
  overshoot_pct: 0.0
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 835.854
  steady_state_error_rad: 0.498544
  index: 2356.08
  steady_state_error_counts: 325.0
  within_tolerance: false
- plant: 1 more sample of dead time
  holds: true
  margins:
    gain_margin_dB: 3.46028
    phase_margin_deg: 17.3711
    peak_sensitivity: 4.24882
    crossover_rad_per_s: 9.6708
    stable: true
  rise_time_s: 0.930351
  overshoot_pct: 5.00988
  settling_time_s: null
  peak_voltage_V: 24.0
  peak_demand_V: 841.916
  steady_state_error_rad: 0.941926
  index: 4500.83
  steady_state_error_counts: 614.041
  within_tolerance: false
notes:
- 'the original controller misses the margins on the model: gain margin 23 dB, phase margin 24.9 deg,
  Ms 2.39'
