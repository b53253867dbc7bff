# steerid 0.1.0 calibrate-bench recordings/bench-example/manifest.yaml
inertia_compensation:
  mass_kg: 202.532
  method: sweeps
  from_sweeps:
    mass_kg: 202.532
    settings:
    - mass_kg: 0.0
      stiffness_error: 4.48812
    - mass_kg: 160.0
      stiffness_error: 0.198328
    - mass_kg: 185.0
      stiffness_error: 0.0339239
    - mass_kg: 210.0
      stiffness_error: 0.00638769
    - mass_kg: 235.0
      stiffness_error: 0.115645
    experiments:
    - uncompensated
    - ic-160
    - ic-185
    - ic-210
    - ic-235
    at_edge_of_grid: false
  from_model:
    mass_kg: 202.809
    std_kg: 8.5507
    std_jackknife_kg: 0.577364
    std_structures_kg: 8.5507
    std_sweeps_kg: null
    repeated_sweeps: []
    experiment: uncompensated
    structure: second-order
    direct_mass_kg: 210.085
    withheld: null
    fitted_mass_kg: 202.809
    stiffness_error_uncompensated: 4.47955
    stiffness_error_compensated: 5.38651e-05
    reduction_pct: 99.9988
delay_compensation:
  delay_ms: 7.2822
  method: sweeps
  table:
  - frequency_Hz: 0.5
    delay_ms: 5.61219
  - frequency_Hz: 1.0
    delay_ms: 5.69977
  - frequency_Hz: 1.5
    delay_ms: 5.87194
  - frequency_Hz: 2.0
    delay_ms: 6.12743
  - frequency_Hz: 2.5
    delay_ms: 6.44416
  - frequency_Hz: 3.0
    delay_ms: 6.84912
  - frequency_Hz: 3.5
    delay_ms: 7.31098
  - frequency_Hz: 4.0
    delay_ms: 7.85171
  - frequency_Hz: 4.5
    delay_ms: 8.30232
  from_sweeps:
    delay_ms: 7.2822
    settings:
    - delay_ms: 0.0
      phase_error: 1.90424
    - delay_ms: 5.0
      phase_error: 0.204181
    - delay_ms: 6.5
      phase_error: 0.0417202
    - delay_ms: 8.0
      phase_error: 0.0384045
    - delay_ms: 9.5
      phase_error: 0.189534
    experiments:
    - ic-210
    - ic-210-dc-5.0
    - ic-210-dc-6.5
    - ic-210-dc-8.0
    - ic-210-dc-9.5
    at_edge_of_grid: false
    inertia_mass_kg: 210.0
    table:
    - frequency_Hz: 0.5
      delay_ms: 5.61219
    - frequency_Hz: 1.0
      delay_ms: 5.69977
    - frequency_Hz: 1.5
      delay_ms: 5.87194
    - frequency_Hz: 2.0
      delay_ms: 6.12743
    - frequency_Hz: 2.5
      delay_ms: 6.44416
    - frequency_Hz: 3.0
      delay_ms: 6.84912
    - frequency_Hz: 3.5
      delay_ms: 7.31098
    - frequency_Hz: 4.0
      delay_ms: 7.85171
    - frequency_Hz: 4.5
      delay_ms: 8.30232
  from_model:
    delay_ms: 7.24056
    std_ms: 0.310415
    std_jackknife_ms: 0.0274695
    std_structures_ms: 0.310415
    std_sweeps_ms: null
    structure: second-order
    table:
    - frequency_Hz: 0.5
      delay_ms: 5.61113
      std_ms: 0.0441726
    - frequency_Hz: 1.0
      delay_ms: 5.70481
      std_ms: 0.0546832
    - frequency_Hz: 1.5
      delay_ms: 5.87737
      std_ms: 0.0755816
    - frequency_Hz: 2.0
      delay_ms: 6.11899
      std_ms: 0.108058
    - frequency_Hz: 2.5
      delay_ms: 6.42991
      std_ms: 0.155169
    - frequency_Hz: 3.0
      delay_ms: 6.81027
      std_ms: 0.220856
    - frequency_Hz: 3.5
      delay_ms: 7.26036
      std_ms: 0.309987
    - frequency_Hz: 4.0
      delay_ms: 7.78041
      std_ms: 0.428453
    - frequency_Hz: 4.5
      delay_ms: 8.21655
      std_ms: 0.540297
    withheld: null
    with_inertia_mass_kg: 202.809
    phase_error_uncompensated: 2.06973
    phase_error_compensated: 0.0192422
    reduction_pct: 99.0703
ratio:
  experiment: ratio
  table:
  - steering_angle_deg: -530.0
    ratio_mm_per_rad: 8.58687
  - steering_angle_deg: -520.0
    ratio_mm_per_rad: 8.56982
  - steering_angle_deg: -510.0
    ratio_mm_per_rad: 8.51962
  - steering_angle_deg: -500.0
    ratio_mm_per_rad: 8.4443
  - steering_angle_deg: -490.0
    ratio_mm_per_rad: 8.349
  - steering_angle_deg: -480.0
    ratio_mm_per_rad: 8.25082
  - steering_angle_deg: -470.0
    ratio_mm_per_rad: 8.15719
  - steering_angle_deg: -460.0
    ratio_mm_per_rad: 8.08036
  - steering_angle_deg: -450.0
    ratio_mm_per_rad: 8.03056
  - steering_angle_deg: -440.0
    ratio_mm_per_rad: 8.01289
  - steering_angle_deg: -430.0
    ratio_mm_per_rad: 8.0309
  - steering_angle_deg: -420.0
    ratio_mm_per_rad: 8.07964
  - steering_angle_deg: -410.0
    ratio_mm_per_rad: 8.15532
  - steering_angle_deg: -400.0
    ratio_mm_per_rad: 8.25101
  - steering_angle_deg: -390.0
    ratio_mm_per_rad: 8.34866
  - steering_angle_deg: -380.0
    ratio_mm_per_rad: 8.44349
  - steering_angle_deg: -370.0
    ratio_mm_per_rad: 8.51986
  - steering_angle_deg: -360.0
    ratio_mm_per_rad: 8.56958
  - steering_angle_deg: -350.0
    ratio_mm_per_rad: 8.58693
  - steering_angle_deg: -340.0
    ratio_mm_per_rad: 8.57129
  - steering_angle_deg: -330.0
    ratio_mm_per_rad: 8.52
  - steering_angle_deg: -320.0
    ratio_mm_per_rad: 8.44184
  - steering_angle_deg: -310.0
    ratio_mm_per_rad: 8.35093
  - steering_angle_deg: -300.0
    ratio_mm_per_rad: 8.24928
  - steering_angle_deg: -290.0
    ratio_mm_per_rad: 8.15726
  - steering_angle_deg: -280.0
    ratio_mm_per_rad: 8.07907
  - steering_angle_deg: -270.0
    ratio_mm_per_rad: 8.0301
  - steering_angle_deg: -260.0
    ratio_mm_per_rad: 8.01382
  - steering_angle_deg: -250.0
    ratio_mm_per_rad: 8.03123
  - steering_angle_deg: -240.0
    ratio_mm_per_rad: 8.0802
  - steering_angle_deg: -230.0
    ratio_mm_per_rad: 8.15596
  - steering_angle_deg: -220.0
    ratio_mm_per_rad: 8.25069
  - steering_angle_deg: -210.0
    ratio_mm_per_rad: 8.35025
  - steering_angle_deg: -200.0
    ratio_mm_per_rad: 8.44352
  - steering_angle_deg: -190.0
    ratio_mm_per_rad: 8.51899
  - steering_angle_deg: -180.0
    ratio_mm_per_rad: 8.57072
  - steering_angle_deg: -170.0
    ratio_mm_per_rad: 8.58589
  - steering_angle_deg: -160.0
    ratio_mm_per_rad: 8.57139
  - steering_angle_deg: -150.0
    ratio_mm_per_rad: 8.52006
  - steering_angle_deg: -140.0
    ratio_mm_per_rad: 8.44159
  - steering_angle_deg: -130.0
    ratio_mm_per_rad: 8.34825
  - steering_angle_deg: -120.0
    ratio_mm_per_rad: 8.24898
  - steering_angle_deg: -110.0
    ratio_mm_per_rad: 8.15503
  - steering_angle_deg: -100.0
    ratio_mm_per_rad: 8.08175
  - steering_angle_deg: -90.0
    ratio_mm_per_rad: 8.02779
  - steering_angle_deg: -80.0
    ratio_mm_per_rad: 8.01266
  - steering_angle_deg: -70.0
    ratio_mm_per_rad: 8.02871
  - steering_angle_deg: -60.0
    ratio_mm_per_rad: 8.0809
  - steering_angle_deg: -50.0
    ratio_mm_per_rad: 8.15558
  - steering_angle_deg: -40.0
    ratio_mm_per_rad: 8.25069
  - steering_angle_deg: -30.0
    ratio_mm_per_rad: 8.35001
  - steering_angle_deg: -20.0
    ratio_mm_per_rad: 8.44382
  - steering_angle_deg: -10.0
    ratio_mm_per_rad: 8.52058
  - steering_angle_deg: -6.10666e-13
    ratio_mm_per_rad: 8.57062
  - steering_angle_deg: 10.0
    ratio_mm_per_rad: 8.58633
  - steering_angle_deg: 20.0
    ratio_mm_per_rad: 8.56919
  - steering_angle_deg: 30.0
    ratio_mm_per_rad: 8.5215
  - steering_angle_deg: 40.0
    ratio_mm_per_rad: 8.44315
  - steering_angle_deg: 50.0
    ratio_mm_per_rad: 8.35053
  - steering_angle_deg: 60.0
    ratio_mm_per_rad: 8.24982
  - steering_angle_deg: 70.0
    ratio_mm_per_rad: 8.15507
  - steering_angle_deg: 80.0
    ratio_mm_per_rad: 8.08069
  - steering_angle_deg: 90.0
    ratio_mm_per_rad: 8.03009
  - steering_angle_deg: 100.0
    ratio_mm_per_rad: 8.01237
  - steering_angle_deg: 110.0
    ratio_mm_per_rad: 8.02983
  - steering_angle_deg: 120.0
    ratio_mm_per_rad: 8.08078
  - steering_angle_deg: 130.0
    ratio_mm_per_rad: 8.15689
  - steering_angle_deg: 140.0
    ratio_mm_per_rad: 8.24992
  - steering_angle_deg: 150.0
    ratio_mm_per_rad: 8.35009
  - steering_angle_deg: 160.0
    ratio_mm_per_rad: 8.44252
  - steering_angle_deg: 170.0
    ratio_mm_per_rad: 8.52147
  - steering_angle_deg: 180.0
    ratio_mm_per_rad: 8.57111
  - steering_angle_deg: 190.0
    ratio_mm_per_rad: 8.58641
  - steering_angle_deg: 200.0
    ratio_mm_per_rad: 8.57037
  - steering_angle_deg: 210.0
    ratio_mm_per_rad: 8.5186
  - steering_angle_deg: 220.0
    ratio_mm_per_rad: 8.44433
  - steering_angle_deg: 230.0
    ratio_mm_per_rad: 8.34926
  - steering_angle_deg: 240.0
    ratio_mm_per_rad: 8.24939
  - steering_angle_deg: 250.0
    ratio_mm_per_rad: 8.15633
  - steering_angle_deg: 260.0
    ratio_mm_per_rad: 8.07921
  - steering_angle_deg: 270.0
    ratio_mm_per_rad: 8.03045
  - steering_angle_deg: 280.0
    ratio_mm_per_rad: 8.01373
  - steering_angle_deg: 290.0
    ratio_mm_per_rad: 8.03088
  - steering_angle_deg: 300.0
    ratio_mm_per_rad: 8.07963
  - steering_angle_deg: 310.0
    ratio_mm_per_rad: 8.15637
  - steering_angle_deg: 320.0
    ratio_mm_per_rad: 8.25005
  - steering_angle_deg: 330.0
    ratio_mm_per_rad: 8.35113
  - steering_angle_deg: 340.0
    ratio_mm_per_rad: 8.44063
  - steering_angle_deg: 350.0
    ratio_mm_per_rad: 8.52063
  - steering_angle_deg: 360.0
    ratio_mm_per_rad: 8.56938
  - steering_angle_deg: 370.0
    ratio_mm_per_rad: 8.5859
  - steering_angle_deg: 380.0
    ratio_mm_per_rad: 8.57015
  - steering_angle_deg: 390.0
    ratio_mm_per_rad: 8.51944
  - steering_angle_deg: 400.0
    ratio_mm_per_rad: 8.44456
  - steering_angle_deg: 410.0
    ratio_mm_per_rad: 8.34934
  - steering_angle_deg: 420.0
    ratio_mm_per_rad: 8.25056
  - steering_angle_deg: 430.0
    ratio_mm_per_rad: 8.15683
  - steering_angle_deg: 440.0
    ratio_mm_per_rad: 8.0805
  - steering_angle_deg: 450.0
    ratio_mm_per_rad: 8.02969
  - steering_angle_deg: 460.0
    ratio_mm_per_rad: 8.01352
  - steering_angle_deg: 470.0
    ratio_mm_per_rad: 8.03093
  - steering_angle_deg: 480.0
    ratio_mm_per_rad: 8.0787
  - steering_angle_deg: 490.0
    ratio_mm_per_rad: 8.15648
  - steering_angle_deg: 500.0
    ratio_mm_per_rad: 8.25002
  - steering_angle_deg: 510.0
    ratio_mm_per_rad: 8.35025
  - steering_angle_deg: 520.0
    ratio_mm_per_rad: 8.44331
  - steering_angle_deg: 530.0
    ratio_mm_per_rad: 8.51955
guidance_sweeps:
- id: uncompensated
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 0.0
  delay_ms: 0.0
  stiffness_error: 4.48812
  phase_error: 2.08481
  stiffness_deviation_max_pct: 38.8763
  stiffness_deviation_mean_pct: 15.3422
  phase_delay_max_deg: 15.8123
  phase_delay_mean_deg: 6.45937
  time_delay_mean_ms: 6.64648
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 0.992688
    phase_deg: -1.33613
    coherence: 0.999991
  - frequency_Hz: 0.333306
    magnitude: 1.00277
    phase_deg: -1.42801
    coherence: 0.999991
  - frequency_Hz: 0.433297
    magnitude: 1.00847
    phase_deg: -0.960394
    coherence: 0.99999
  - frequency_Hz: 0.533289
    magnitude: 0.997605
    phase_deg: -0.4124
    coherence: 0.999963
  - frequency_Hz: 0.633281
    magnitude: 0.980392
    phase_deg: -1.25762
    coherence: 0.99993
  - frequency_Hz: 0.733272
    magnitude: 0.995957
    phase_deg: -1.95355
    coherence: 0.999947
  - frequency_Hz: 0.833264
    magnitude: 0.983693
    phase_deg: -1.12813
    coherence: 0.999893
  - frequency_Hz: 0.933256
    magnitude: 0.982713
    phase_deg: -2.40587
    coherence: 0.999911
  - frequency_Hz: 1.03325
    magnitude: 0.9758
    phase_deg: -1.68729
    coherence: 0.99984
  - frequency_Hz: 1.13324
    magnitude: 0.979259
    phase_deg: -2.54012
    coherence: 0.99988
  - frequency_Hz: 1.23323
    magnitude: 0.963814
    phase_deg: -2.6609
    coherence: 0.99983
  - frequency_Hz: 1.33322
    magnitude: 0.96261
    phase_deg: -2.50152
    coherence: 0.999792
  - frequency_Hz: 1.43321
    magnitude: 0.961422
    phase_deg: -2.90161
    coherence: 0.999804
  - frequency_Hz: 1.53321
    magnitude: 0.954143
    phase_deg: -3.27587
    coherence: 0.999835
  - frequency_Hz: 1.6332
    magnitude: 0.946162
    phase_deg: -3.5057
    coherence: 0.999844
  - frequency_Hz: 1.73319
    magnitude: 0.939014
    phase_deg: -3.69073
    coherence: 0.999832
  - frequency_Hz: 1.83318
    magnitude: 0.931534
    phase_deg: -3.85748
    coherence: 0.999838
  - frequency_Hz: 1.93317
    magnitude: 0.922741
    phase_deg: -4.12106
    coherence: 0.999814
  - frequency_Hz: 2.03316
    magnitude: 0.91389
    phase_deg: -4.50798
    coherence: 0.999783
  - frequency_Hz: 2.13316
    magnitude: 0.908631
    phase_deg: -4.86175
    coherence: 0.999742
  - frequency_Hz: 2.23315
    magnitude: 0.902427
    phase_deg: -4.84342
    coherence: 0.999779
  - frequency_Hz: 2.33314
    magnitude: 0.886494
    phase_deg: -5.08721
    coherence: 0.999801
  - frequency_Hz: 2.43313
    magnitude: 0.88205
    phase_deg: -5.79579
    coherence: 0.999762
  - frequency_Hz: 2.53312
    magnitude: 0.869392
    phase_deg: -5.52906
    coherence: 0.999773
  - frequency_Hz: 2.63311
    magnitude: 0.861385
    phase_deg: -6.3682
    coherence: 0.999764
  - frequency_Hz: 2.73311
    magnitude: 0.846184
    phase_deg: -6.22359
    coherence: 0.999749
  - frequency_Hz: 2.8331
    magnitude: 0.842103
    phase_deg: -6.70505
    coherence: 0.999751
  - frequency_Hz: 2.93309
    magnitude: 0.826154
    phase_deg: -7.30615
    coherence: 0.99978
  - frequency_Hz: 3.03308
    magnitude: 0.811847
    phase_deg: -7.42998
    coherence: 0.999704
  - frequency_Hz: 3.13307
    magnitude: 0.801211
    phase_deg: -7.67122
    coherence: 0.999622
  - frequency_Hz: 3.23306
    magnitude: 0.789647
    phase_deg: -8.08972
    coherence: 0.999606
  - frequency_Hz: 3.33306
    magnitude: 0.776386
    phase_deg: -8.53128
    coherence: 0.999602
  - frequency_Hz: 3.43305
    magnitude: 0.762511
    phase_deg: -9.0461
    coherence: 0.999573
  - frequency_Hz: 3.53304
    magnitude: 0.749208
    phase_deg: -9.56546
    coherence: 0.999527
  - frequency_Hz: 3.63303
    magnitude: 0.737175
    phase_deg: -10.0429
    coherence: 0.999489
  - frequency_Hz: 3.73302
    magnitude: 0.724412
    phase_deg: -10.2312
    coherence: 0.999632
  - frequency_Hz: 3.83301
    magnitude: 0.70391
    phase_deg: -10.4454
    coherence: 0.999846
  - frequency_Hz: 3.93301
    magnitude: 0.686568
    phase_deg: -11.782
    coherence: 0.999593
  - frequency_Hz: 4.033
    magnitude: 0.682496
    phase_deg: -11.8781
    coherence: 0.999583
  - frequency_Hz: 4.13299
    magnitude: 0.651519
    phase_deg: -12.3959
    coherence: 0.999844
  - frequency_Hz: 4.23298
    magnitude: 0.652255
    phase_deg: -13.4503
    coherence: 0.999515
  - frequency_Hz: 4.33297
    magnitude: 0.617189
    phase_deg: -14.0576
    coherence: 0.999841
  - frequency_Hz: 4.43296
    magnitude: 0.616742
    phase_deg: -13.6194
    coherence: 0.999875
  - frequency_Hz: 4.53296
    magnitude: 0.597123
    phase_deg: -16.4607
    coherence: 0.999618
  - frequency_Hz: 4.63295
    magnitude: 0.566036
    phase_deg: -16.7627
    coherence: 0.999861
  - frequency_Hz: 4.73294
    magnitude: 0.547587
    phase_deg: -16.4947
    coherence: 0.999951
  - frequency_Hz: 4.83293
    magnitude: 0.535275
    phase_deg: -16.5015
    coherence: 0.999976
  - frequency_Hz: 4.93292
    magnitude: 0.527009
    phase_deg: -16.7728
    coherence: 0.999976
- id: ic-160
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 160.0
  delay_ms: 0.0
  stiffness_error: 0.198328
  phase_error: 1.9325
  stiffness_deviation_max_pct: 8.14741
  stiffness_deviation_mean_pct: 3.24966
  phase_delay_max_deg: 13.6645
  phase_delay_mean_deg: 6.32054
  time_delay_mean_ms: 6.58977
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 0.998292
    phase_deg: -0.693664
    coherence: 0.999999
  - frequency_Hz: 0.333306
    magnitude: 1.0008
    phase_deg: -0.854887
    coherence: 0.999999
  - frequency_Hz: 0.433297
    magnitude: 1.00216
    phase_deg: -0.882185
    coherence: 1.0
  - frequency_Hz: 0.533289
    magnitude: 0.999498
    phase_deg: -0.897879
    coherence: 0.999998
  - frequency_Hz: 0.633281
    magnitude: 0.995447
    phase_deg: -1.28358
    coherence: 0.999994
  - frequency_Hz: 0.733272
    magnitude: 0.999469
    phase_deg: -1.57922
    coherence: 0.999998
  - frequency_Hz: 0.833264
    magnitude: 0.996175
    phase_deg: -1.56199
    coherence: 0.999991
  - frequency_Hz: 0.933256
    magnitude: 0.996608
    phase_deg: -2.02107
    coherence: 0.999994
  - frequency_Hz: 1.03325
    magnitude: 0.994328
    phase_deg: -1.99525
    coherence: 0.999988
  - frequency_Hz: 1.13324
    magnitude: 0.995673
    phase_deg: -2.37548
    coherence: 0.999996
  - frequency_Hz: 1.23323
    magnitude: 0.991962
    phase_deg: -2.57566
    coherence: 0.999983
  - frequency_Hz: 1.33322
    magnitude: 0.991532
    phase_deg: -2.72063
    coherence: 0.999984
  - frequency_Hz: 1.43321
    magnitude: 0.991598
    phase_deg: -2.97112
    coherence: 0.999992
  - frequency_Hz: 1.53321
    magnitude: 0.990375
    phase_deg: -3.24125
    coherence: 0.999993
  - frequency_Hz: 1.6332
    magnitude: 0.988251
    phase_deg: -3.48397
    coherence: 0.999993
  - frequency_Hz: 1.73319
    magnitude: 0.986644
    phase_deg: -3.7064
    coherence: 0.999992
  - frequency_Hz: 1.83318
    magnitude: 0.985229
    phase_deg: -3.9503
    coherence: 0.999991
  - frequency_Hz: 1.93317
    magnitude: 0.983023
    phase_deg: -4.20318
    coherence: 0.999992
  - frequency_Hz: 2.03316
    magnitude: 0.981415
    phase_deg: -4.50158
    coherence: 0.999989
  - frequency_Hz: 2.13316
    magnitude: 0.980386
    phase_deg: -4.75525
    coherence: 0.999982
  - frequency_Hz: 2.23315
    magnitude: 0.978543
    phase_deg: -4.93518
    coherence: 0.999983
  - frequency_Hz: 2.33314
    magnitude: 0.975249
    phase_deg: -5.25915
    coherence: 0.999989
  - frequency_Hz: 2.43313
    magnitude: 0.974635
    phase_deg: -5.60282
    coherence: 0.999986
  - frequency_Hz: 2.53312
    magnitude: 0.971426
    phase_deg: -5.79026
    coherence: 0.999985
  - frequency_Hz: 2.63311
    magnitude: 0.9705
    phase_deg: -6.19707
    coherence: 0.999987
  - frequency_Hz: 2.73311
    magnitude: 0.966408
    phase_deg: -6.42867
    coherence: 0.999982
  - frequency_Hz: 2.8331
    magnitude: 0.966158
    phase_deg: -6.74283
    coherence: 0.999988
  - frequency_Hz: 2.93309
    magnitude: 0.963097
    phase_deg: -7.14835
    coherence: 0.999987
  - frequency_Hz: 3.03308
    magnitude: 0.959412
    phase_deg: -7.46955
    coherence: 0.999978
  - frequency_Hz: 3.13307
    magnitude: 0.957162
    phase_deg: -7.75461
    coherence: 0.999976
  - frequency_Hz: 3.23306
    magnitude: 0.954919
    phase_deg: -8.12295
    coherence: 0.999976
  - frequency_Hz: 3.33306
    magnitude: 0.952447
    phase_deg: -8.50068
    coherence: 0.999979
  - frequency_Hz: 3.43305
    magnitude: 0.949402
    phase_deg: -8.90479
    coherence: 0.999977
  - frequency_Hz: 3.53304
    magnitude: 0.946792
    phase_deg: -9.28936
    coherence: 0.999971
  - frequency_Hz: 3.63303
    magnitude: 0.944848
    phase_deg: -9.67509
    coherence: 0.999966
  - frequency_Hz: 3.73302
    magnitude: 0.94196
    phase_deg: -10.026
    coherence: 0.999977
  - frequency_Hz: 3.83301
    magnitude: 0.937278
    phase_deg: -10.4295
    coherence: 0.999995
  - frequency_Hz: 3.93301
    magnitude: 0.934729
    phase_deg: -11.0327
    coherence: 0.99998
  - frequency_Hz: 4.033
    magnitude: 0.933827
    phase_deg: -11.301
    coherence: 0.999971
  - frequency_Hz: 4.13299
    magnitude: 0.926824
    phase_deg: -11.8806
    coherence: 0.999996
  - frequency_Hz: 4.23298
    magnitude: 0.928927
    phase_deg: -12.3026
    coherence: 0.999969
  - frequency_Hz: 4.33297
    magnitude: 0.920962
    phase_deg: -12.9344
    coherence: 0.999994
  - frequency_Hz: 4.43296
    magnitude: 0.920128
    phase_deg: -13.1111
    coherence: 0.999991
  - frequency_Hz: 4.53296
    magnitude: 0.919464
    phase_deg: -14.0059
    coherence: 0.999975
  - frequency_Hz: 4.63295
    magnitude: 0.911752
    phase_deg: -14.5804
    coherence: 0.999991
  - frequency_Hz: 4.73294
    magnitude: 0.906767
    phase_deg: -14.9321
    coherence: 0.999996
  - frequency_Hz: 4.83293
    magnitude: 0.904071
    phase_deg: -15.3119
    coherence: 0.999997
  - frequency_Hz: 4.93292
    magnitude: 0.90189
    phase_deg: -15.6768
    coherence: 0.999996
  stiffness_error_reduction_pct: 95.581
  phase_error_reduction_pct: 7.30577
- id: ic-185
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 185.0
  delay_ms: 0.0
  stiffness_error: 0.0339239
  phase_error: 1.91636
  stiffness_deviation_max_pct: 3.37122
  stiffness_deviation_mean_pct: 1.35942
  phase_delay_max_deg: 13.4659
  phase_delay_mean_deg: 6.30387
  time_delay_mean_ms: 6.58603
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 0.999124
    phase_deg: -0.565414
    coherence: 0.999998
  - frequency_Hz: 0.333306
    magnitude: 1.00048
    phase_deg: -0.775253
    coherence: 0.999999
  - frequency_Hz: 0.433297
    magnitude: 1.00104
    phase_deg: -0.862534
    coherence: 1.0
  - frequency_Hz: 0.533289
    magnitude: 0.999663
    phase_deg: -0.977171
    coherence: 0.999998
  - frequency_Hz: 0.633281
    magnitude: 0.997468
    phase_deg: -1.28333
    coherence: 0.999997
  - frequency_Hz: 0.733272
    magnitude: 0.999981
    phase_deg: -1.53158
    coherence: 0.999999
  - frequency_Hz: 0.833264
    magnitude: 0.998029
    phase_deg: -1.63874
    coherence: 0.999997
  - frequency_Hz: 0.933256
    magnitude: 0.998757
    phase_deg: -1.96238
    coherence: 0.999998
  - frequency_Hz: 1.03325
    magnitude: 0.997335
    phase_deg: -2.08321
    coherence: 0.999994
  - frequency_Hz: 1.13324
    magnitude: 0.998558
    phase_deg: -2.33479
    coherence: 0.999999
  - frequency_Hz: 1.23323
    magnitude: 0.996596
    phase_deg: -2.5615
    coherence: 0.999994
  - frequency_Hz: 1.33322
    magnitude: 0.996205
    phase_deg: -2.75544
    coherence: 0.999993
  - frequency_Hz: 1.43321
    magnitude: 0.996081
    phase_deg: -2.97198
    coherence: 0.999997
  - frequency_Hz: 1.53321
    magnitude: 0.995636
    phase_deg: -3.22932
    coherence: 0.999998
  - frequency_Hz: 1.6332
    magnitude: 0.994618
    phase_deg: -3.4798
    coherence: 0.999998
  - frequency_Hz: 1.73319
    magnitude: 0.994259
    phase_deg: -3.69685
    coherence: 0.999997
  - frequency_Hz: 1.83318
    magnitude: 0.993372
    phase_deg: -3.95223
    coherence: 0.999998
  - frequency_Hz: 1.93317
    magnitude: 0.992656
    phase_deg: -4.20704
    coherence: 0.999997
  - frequency_Hz: 2.03316
    magnitude: 0.992053
    phase_deg: -4.4879
    coherence: 0.999995
  - frequency_Hz: 2.13316
    magnitude: 0.991592
    phase_deg: -4.7421
    coherence: 0.999993
  - frequency_Hz: 2.23315
    magnitude: 0.990851
    phase_deg: -4.94925
    coherence: 0.999993
  - frequency_Hz: 2.33314
    magnitude: 0.989262
    phase_deg: -5.28484
    coherence: 0.999995
  - frequency_Hz: 2.43313
    magnitude: 0.989535
    phase_deg: -5.58135
    coherence: 0.999993
  - frequency_Hz: 2.53312
    magnitude: 0.987299
    phase_deg: -5.83427
    coherence: 0.999995
  - frequency_Hz: 2.63311
    magnitude: 0.987449
    phase_deg: -6.1522
    coherence: 0.999993
  - frequency_Hz: 2.73311
    magnitude: 0.985082
    phase_deg: -6.44666
    coherence: 0.999993
  - frequency_Hz: 2.8331
    magnitude: 0.985722
    phase_deg: -6.74518
    coherence: 0.999993
  - frequency_Hz: 2.93309
    magnitude: 0.984334
    phase_deg: -7.13557
    coherence: 0.999994
  - frequency_Hz: 3.03308
    magnitude: 0.982853
    phase_deg: -7.45312
    coherence: 0.999988
  - frequency_Hz: 3.13307
    magnitude: 0.981356
    phase_deg: -7.77756
    coherence: 0.999988
  - frequency_Hz: 3.23306
    magnitude: 0.980981
    phase_deg: -8.11753
    coherence: 0.99999
  - frequency_Hz: 3.33306
    magnitude: 0.979844
    phase_deg: -8.47289
    coherence: 0.999989
  - frequency_Hz: 3.43305
    magnitude: 0.978682
    phase_deg: -8.87519
    coherence: 0.999987
  - frequency_Hz: 3.53304
    magnitude: 0.977954
    phase_deg: -9.25597
    coherence: 0.999986
  - frequency_Hz: 3.63303
    magnitude: 0.977236
    phase_deg: -9.62838
    coherence: 0.999982
  - frequency_Hz: 3.73302
    magnitude: 0.975775
    phase_deg: -9.98384
    coherence: 0.999988
  - frequency_Hz: 3.83301
    magnitude: 0.973627
    phase_deg: -10.4228
    coherence: 0.999998
  - frequency_Hz: 3.93301
    magnitude: 0.973588
    phase_deg: -10.9636
    coherence: 0.999989
  - frequency_Hz: 4.033
    magnitude: 0.973025
    phase_deg: -11.2437
    coherence: 0.999984
  - frequency_Hz: 4.13299
    magnitude: 0.969835
    phase_deg: -11.8228
    coherence: 0.999997
  - frequency_Hz: 4.23298
    magnitude: 0.972135
    phase_deg: -12.1703
    coherence: 0.999981
  - frequency_Hz: 4.33297
    magnitude: 0.968308
    phase_deg: -12.8174
    coherence: 0.999995
  - frequency_Hz: 4.43296
    magnitude: 0.967563
    phase_deg: -13.0509
    coherence: 0.999995
  - frequency_Hz: 4.53296
    magnitude: 0.969913
    phase_deg: -13.7643
    coherence: 0.999985
  - frequency_Hz: 4.63295
    magnitude: 0.965942
    phase_deg: -14.3761
    coherence: 0.999994
  - frequency_Hz: 4.73294
    magnitude: 0.962834
    phase_deg: -14.8096
    coherence: 0.999995
  - frequency_Hz: 4.83293
    magnitude: 0.961791
    phase_deg: -15.2038
    coherence: 0.999996
  - frequency_Hz: 4.93292
    magnitude: 0.960831
    phase_deg: -15.6293
    coherence: 0.999996
  stiffness_error_reduction_pct: 99.2441
  phase_error_reduction_pct: 8.07967
- id: ic-210
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 210.0
  delay_ms: 0.0
  stiffness_error: 0.00638769
  phase_error: 1.90424
  stiffness_deviation_max_pct: 1.96181
  stiffness_deviation_mean_pct: 0.532589
  phase_delay_max_deg: 13.2884
  phase_delay_mean_deg: 6.29251
  time_delay_mean_ms: 6.58435
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 1.00063
    phase_deg: -0.478012
    coherence: 0.999999
  - frequency_Hz: 0.333306
    magnitude: 1.00008
    phase_deg: -0.664937
    coherence: 1.0
  - frequency_Hz: 0.433297
    magnitude: 0.999805
    phase_deg: -0.860284
    coherence: 0.999999
  - frequency_Hz: 0.533289
    magnitude: 0.999718
    phase_deg: -1.05036
    coherence: 0.999999
  - frequency_Hz: 0.633281
    magnitude: 1.00018
    phase_deg: -1.28363
    coherence: 0.999999
  - frequency_Hz: 0.733272
    magnitude: 1.00066
    phase_deg: -1.48961
    coherence: 0.999999
  - frequency_Hz: 0.833264
    magnitude: 0.99988
    phase_deg: -1.69301
    coherence: 0.999999
  - frequency_Hz: 0.933256
    magnitude: 1.00091
    phase_deg: -1.8927
    coherence: 0.999999
  - frequency_Hz: 1.03325
    magnitude: 1.00018
    phase_deg: -2.12128
    coherence: 0.999998
  - frequency_Hz: 1.13324
    magnitude: 1.00089
    phase_deg: -2.32037
    coherence: 1.0
  - frequency_Hz: 1.23323
    magnitude: 1.00074
    phase_deg: -2.56702
    coherence: 0.999999
  - frequency_Hz: 1.33322
    magnitude: 1.00062
    phase_deg: -2.76905
    coherence: 0.999997
  - frequency_Hz: 1.43321
    magnitude: 1.00123
    phase_deg: -3.00042
    coherence: 0.999998
  - frequency_Hz: 1.53321
    magnitude: 1.00133
    phase_deg: -3.22307
    coherence: 0.999999
  - frequency_Hz: 1.6332
    magnitude: 1.00131
    phase_deg: -3.45346
    coherence: 0.999999
  - frequency_Hz: 1.73319
    magnitude: 1.00147
    phase_deg: -3.70492
    coherence: 0.999999
  - frequency_Hz: 1.83318
    magnitude: 1.00156
    phase_deg: -3.96886
    coherence: 0.999999
  - frequency_Hz: 1.93317
    magnitude: 1.00159
    phase_deg: -4.22164
    coherence: 0.999998
  - frequency_Hz: 2.03316
    magnitude: 1.00225
    phase_deg: -4.49879
    coherence: 0.999996
  - frequency_Hz: 2.13316
    magnitude: 1.00269
    phase_deg: -4.73442
    coherence: 0.999995
  - frequency_Hz: 2.23315
    magnitude: 1.00268
    phase_deg: -4.98369
    coherence: 0.999997
  - frequency_Hz: 2.33314
    magnitude: 1.00275
    phase_deg: -5.30568
    coherence: 0.999997
  - frequency_Hz: 2.43313
    magnitude: 1.00379
    phase_deg: -5.57075
    coherence: 0.999995
  - frequency_Hz: 2.53312
    magnitude: 1.00322
    phase_deg: -5.85236
    coherence: 0.999996
  - frequency_Hz: 2.63311
    magnitude: 1.00462
    phase_deg: -6.15455
    coherence: 0.999997
  - frequency_Hz: 2.73311
    magnitude: 1.00388
    phase_deg: -6.50117
    coherence: 0.999994
  - frequency_Hz: 2.8331
    magnitude: 1.00515
    phase_deg: -6.75343
    coherence: 0.999995
  - frequency_Hz: 2.93309
    magnitude: 1.00577
    phase_deg: -7.09307
    coherence: 0.999996
  - frequency_Hz: 3.03308
    magnitude: 1.00576
    phase_deg: -7.45327
    coherence: 0.999994
  - frequency_Hz: 3.13307
    magnitude: 1.00594
    phase_deg: -7.77523
    coherence: 0.99999
  - frequency_Hz: 3.23306
    magnitude: 1.00674
    phase_deg: -8.13086
    coherence: 0.999992
  - frequency_Hz: 3.33306
    magnitude: 1.00732
    phase_deg: -8.48108
    coherence: 0.999992
  - frequency_Hz: 3.43305
    magnitude: 1.00794
    phase_deg: -8.8377
    coherence: 0.99999
  - frequency_Hz: 3.53304
    magnitude: 1.00901
    phase_deg: -9.23459
    coherence: 0.999987
  - frequency_Hz: 3.63303
    magnitude: 1.00974
    phase_deg: -9.6061
    coherence: 0.999984
  - frequency_Hz: 3.73302
    magnitude: 1.00979
    phase_deg: -9.97881
    coherence: 0.999992
  - frequency_Hz: 3.83301
    magnitude: 1.01006
    phase_deg: -10.3915
    coherence: 0.999999
  - frequency_Hz: 3.93301
    magnitude: 1.01238
    phase_deg: -10.8858
    coherence: 0.999989
  - frequency_Hz: 4.033
    magnitude: 1.01259
    phase_deg: -11.1769
    coherence: 0.99999
  - frequency_Hz: 4.13299
    magnitude: 1.01312
    phase_deg: -11.7661
    coherence: 0.999995
  - frequency_Hz: 4.23298
    magnitude: 1.01524
    phase_deg: -12.0848
    coherence: 0.999987
  - frequency_Hz: 4.33297
    magnitude: 1.01566
    phase_deg: -12.7104
    coherence: 0.999994
  - frequency_Hz: 4.43296
    magnitude: 1.01505
    phase_deg: -12.9939
    coherence: 0.999997
  - frequency_Hz: 4.53296
    magnitude: 1.0204
    phase_deg: -13.5653
    coherence: 0.999987
  - frequency_Hz: 4.63295
    magnitude: 1.02005
    phase_deg: -14.1943
    coherence: 0.999992
  - frequency_Hz: 4.73294
    magnitude: 1.0191
    phase_deg: -14.6824
    coherence: 0.999994
  - frequency_Hz: 4.83293
    magnitude: 1.01936
    phase_deg: -15.1206
    coherence: 0.999995
  - frequency_Hz: 4.93292
    magnitude: 1.01987
    phase_deg: -15.5374
    coherence: 0.999994
  stiffness_error_reduction_pct: 99.8577
  phase_error_reduction_pct: 8.66107
- id: ic-235
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 235.0
  delay_ms: 0.0
  stiffness_error: 0.115645
  phase_error: 1.89291
  stiffness_deviation_max_pct: 6.82125
  stiffness_deviation_mean_pct: 2.42303
  phase_delay_max_deg: 13.1083
  phase_delay_mean_deg: 6.2809
  time_delay_mean_ms: 6.58277
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 1.00125
    phase_deg: -0.374332
    coherence: 0.999999
  - frequency_Hz: 0.333306
    magnitude: 0.999894
    phase_deg: -0.590515
    coherence: 0.999999
  - frequency_Hz: 0.433297
    magnitude: 0.999106
    phase_deg: -0.841141
    coherence: 0.999998
  - frequency_Hz: 0.533289
    magnitude: 1.00013
    phase_deg: -1.13587
    coherence: 0.999998
  - frequency_Hz: 0.633281
    magnitude: 1.00254
    phase_deg: -1.28745
    coherence: 1.0
  - frequency_Hz: 0.733272
    magnitude: 1.00097
    phase_deg: -1.41048
    coherence: 0.999998
  - frequency_Hz: 0.833264
    magnitude: 1.00189
    phase_deg: -1.753
    coherence: 0.999998
  - frequency_Hz: 0.933256
    magnitude: 1.0031
    phase_deg: -1.8599
    coherence: 0.999998
  - frequency_Hz: 1.03325
    magnitude: 1.0032
    phase_deg: -2.16562
    coherence: 0.999996
  - frequency_Hz: 1.13324
    magnitude: 1.00354
    phase_deg: -2.30823
    coherence: 0.999996
  - frequency_Hz: 1.23323
    magnitude: 1.00533
    phase_deg: -2.56572
    coherence: 0.999999
  - frequency_Hz: 1.33322
    magnitude: 1.00532
    phase_deg: -2.8114
    coherence: 0.999995
  - frequency_Hz: 1.43321
    magnitude: 1.00571
    phase_deg: -3.01313
    coherence: 0.999993
  - frequency_Hz: 1.53321
    magnitude: 1.00684
    phase_deg: -3.22221
    coherence: 0.999995
  - frequency_Hz: 1.6332
    magnitude: 1.00812
    phase_deg: -3.47128
    coherence: 0.999996
  - frequency_Hz: 1.73319
    magnitude: 1.00907
    phase_deg: -3.706
    coherence: 0.999996
  - frequency_Hz: 1.83318
    magnitude: 1.00996
    phase_deg: -3.97295
    coherence: 0.999996
  - frequency_Hz: 1.93317
    magnitude: 1.01157
    phase_deg: -4.22403
    coherence: 0.999993
  - frequency_Hz: 2.03316
    magnitude: 1.01277
    phase_deg: -4.4808
    coherence: 0.999992
  - frequency_Hz: 2.13316
    magnitude: 1.01403
    phase_deg: -4.71091
    coherence: 0.999993
  - frequency_Hz: 2.23315
    magnitude: 1.01467
    phase_deg: -5.00929
    coherence: 0.999994
  - frequency_Hz: 2.33314
    magnitude: 1.01707
    phase_deg: -5.31648
    coherence: 0.999994
  - frequency_Hz: 2.43313
    magnitude: 1.01863
    phase_deg: -5.53874
    coherence: 0.999992
  - frequency_Hz: 2.53312
    magnitude: 1.01907
    phase_deg: -5.88954
    coherence: 0.999996
  - frequency_Hz: 2.63311
    magnitude: 1.02142
    phase_deg: -6.13415
    coherence: 0.999994
  - frequency_Hz: 2.73311
    magnitude: 1.02309
    phase_deg: -6.51572
    coherence: 0.999992
  - frequency_Hz: 2.8331
    magnitude: 1.02436
    phase_deg: -6.74591
    coherence: 0.999991
  - frequency_Hz: 2.93309
    magnitude: 1.02703
    phase_deg: -7.07751
    coherence: 0.999994
  - frequency_Hz: 3.03308
    magnitude: 1.02866
    phase_deg: -7.44605
    coherence: 0.999992
  - frequency_Hz: 3.13307
    magnitude: 1.03024
    phase_deg: -7.79458
    coherence: 0.999986
  - frequency_Hz: 3.23306
    magnitude: 1.03249
    phase_deg: -8.1147
    coherence: 0.999985
  - frequency_Hz: 3.33306
    magnitude: 1.03468
    phase_deg: -8.47838
    coherence: 0.999986
  - frequency_Hz: 3.43305
    magnitude: 1.03747
    phase_deg: -8.83059
    coherence: 0.999985
  - frequency_Hz: 3.53304
    magnitude: 1.03976
    phase_deg: -9.20374
    coherence: 0.999981
  - frequency_Hz: 3.63303
    magnitude: 1.0421
    phase_deg: -9.56137
    coherence: 0.999985
  - frequency_Hz: 3.73302
    magnitude: 1.04369
    phase_deg: -9.95441
    coherence: 0.999993
  - frequency_Hz: 3.83301
    magnitude: 1.04635
    phase_deg: -10.4169
    coherence: 0.999996
  - frequency_Hz: 3.93301
    magnitude: 1.05135
    phase_deg: -10.8051
    coherence: 0.999983
  - frequency_Hz: 4.033
    magnitude: 1.05218
    phase_deg: -11.1359
    coherence: 0.999992
  - frequency_Hz: 4.13299
    magnitude: 1.05595
    phase_deg: -11.7184
    coherence: 0.999992
  - frequency_Hz: 4.23298
    magnitude: 1.05828
    phase_deg: -11.9686
    coherence: 0.999988
  - frequency_Hz: 4.33297
    magnitude: 1.06289
    phase_deg: -12.6225
    coherence: 0.999989
  - frequency_Hz: 4.43296
    magnitude: 1.06248
    phase_deg: -12.9591
    coherence: 0.999999
  - frequency_Hz: 4.53296
    magnitude: 1.07086
    phase_deg: -13.3753
    coherence: 0.999984
  - frequency_Hz: 4.63295
    magnitude: 1.07409
    phase_deg: -14.0317
    coherence: 0.999991
  - frequency_Hz: 4.73294
    magnitude: 1.07531
    phase_deg: -14.57
    coherence: 0.999994
  - frequency_Hz: 4.83293
    magnitude: 1.07671
    phase_deg: -15.0514
    coherence: 0.999995
  - frequency_Hz: 4.93292
    magnitude: 1.07831
    phase_deg: -15.4465
    coherence: 0.999996
  stiffness_error_reduction_pct: 97.4233
  phase_error_reduction_pct: 9.20467
- id: ic-210-dc-5.0
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 210.0
  delay_ms: 5.0
  stiffness_error: 0.00798456
  phase_error: 0.204181
  stiffness_deviation_max_pct: 1.77022
  stiffness_deviation_mean_pct: 0.654166
  phase_delay_max_deg: 5.30301
  phase_delay_mean_deg: 1.79854
  time_delay_mean_ms: 1.61501
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 1.00028
    phase_deg: -0.0256667
    coherence: 1.0
  - frequency_Hz: 0.333306
    magnitude: 1.00028
    phase_deg: -0.0355324
    coherence: 1.0
  - frequency_Hz: 0.433297
    magnitude: 0.999706
    phase_deg: -0.0661213
    coherence: 1.0
  - frequency_Hz: 0.533289
    magnitude: 0.999984
    phase_deg: -0.128162
    coherence: 1.0
  - frequency_Hz: 0.633281
    magnitude: 1.00081
    phase_deg: -0.152443
    coherence: 1.0
  - frequency_Hz: 0.733272
    magnitude: 1.00058
    phase_deg: -0.126671
    coherence: 1.0
  - frequency_Hz: 0.833264
    magnitude: 1.00034
    phase_deg: -0.218403
    coherence: 0.999999
  - frequency_Hz: 0.933256
    magnitude: 1.00135
    phase_deg: -0.203569
    coherence: 1.0
  - frequency_Hz: 1.03325
    magnitude: 1.00088
    phase_deg: -0.274602
    coherence: 0.999999
  - frequency_Hz: 1.13324
    magnitude: 1.00121
    phase_deg: -0.269883
    coherence: 0.999999
  - frequency_Hz: 1.23323
    magnitude: 1.0018
    phase_deg: -0.343587
    coherence: 0.999999
  - frequency_Hz: 1.33322
    magnitude: 1.00155
    phase_deg: -0.38427
    coherence: 0.999998
  - frequency_Hz: 1.43321
    magnitude: 1.00177
    phase_deg: -0.430664
    coherence: 0.999999
  - frequency_Hz: 1.53321
    magnitude: 1.00217
    phase_deg: -0.474286
    coherence: 0.999999
  - frequency_Hz: 1.6332
    magnitude: 1.00277
    phase_deg: -0.530402
    coherence: 0.999999
  - frequency_Hz: 1.73319
    magnitude: 1.00298
    phase_deg: -0.610861
    coherence: 1.0
  - frequency_Hz: 1.83318
    magnitude: 1.003
    phase_deg: -0.656399
    coherence: 0.999999
  - frequency_Hz: 1.93317
    magnitude: 1.00383
    phase_deg: -0.74398
    coherence: 0.999998
  - frequency_Hz: 2.03316
    magnitude: 1.00387
    phase_deg: -0.842613
    coherence: 0.999998
  - frequency_Hz: 2.13316
    magnitude: 1.00418
    phase_deg: -0.893976
    coherence: 0.999997
  - frequency_Hz: 2.23315
    magnitude: 1.00419
    phase_deg: -0.978973
    coherence: 0.999998
  - frequency_Hz: 2.33314
    magnitude: 1.00486
    phase_deg: -1.11701
    coherence: 0.999998
  - frequency_Hz: 2.43313
    magnitude: 1.00559
    phase_deg: -1.19
    coherence: 0.999997
  - frequency_Hz: 2.53312
    magnitude: 1.00529
    phase_deg: -1.34123
    coherence: 0.999998
  - frequency_Hz: 2.63311
    magnitude: 1.00649
    phase_deg: -1.42334
    coherence: 0.999997
  - frequency_Hz: 2.73311
    magnitude: 1.00643
    phase_deg: -1.59773
    coherence: 0.999997
  - frequency_Hz: 2.8331
    magnitude: 1.00705
    phase_deg: -1.68618
    coherence: 0.999996
  - frequency_Hz: 2.93309
    magnitude: 1.00805
    phase_deg: -1.83522
    coherence: 0.999997
  - frequency_Hz: 3.03308
    magnitude: 1.008
    phase_deg: -2.03309
    coherence: 0.999996
  - frequency_Hz: 3.13307
    magnitude: 1.00825
    phase_deg: -2.19227
    coherence: 0.999994
  - frequency_Hz: 3.23306
    magnitude: 1.00886
    phase_deg: -2.33494
    coherence: 0.999992
  - frequency_Hz: 3.33306
    magnitude: 1.00951
    phase_deg: -2.5197
    coherence: 0.999994
  - frequency_Hz: 3.43305
    magnitude: 1.01004
    phase_deg: -2.73043
    coherence: 0.999992
  - frequency_Hz: 3.53304
    magnitude: 1.01078
    phase_deg: -2.93148
    coherence: 0.999992
  - frequency_Hz: 3.63303
    magnitude: 1.01138
    phase_deg: -3.13397
    coherence: 0.999991
  - frequency_Hz: 3.73302
    magnitude: 1.01124
    phase_deg: -3.31641
    coherence: 0.999996
  - frequency_Hz: 3.83301
    magnitude: 1.01152
    phase_deg: -3.60943
    coherence: 0.999999
  - frequency_Hz: 3.93301
    magnitude: 1.01359
    phase_deg: -3.87765
    coherence: 0.999992
  - frequency_Hz: 4.033
    magnitude: 1.01325
    phase_deg: -4.00979
    coherence: 0.999994
  - frequency_Hz: 4.13299
    magnitude: 1.0136
    phase_deg: -4.43343
    coherence: 0.999997
  - frequency_Hz: 4.23298
    magnitude: 1.0151
    phase_deg: -4.55027
    coherence: 0.999992
  - frequency_Hz: 4.33297
    magnitude: 1.01562
    phase_deg: -5.0307
    coherence: 0.999996
  - frequency_Hz: 4.43296
    magnitude: 1.01416
    phase_deg: -5.15996
    coherence: 0.999999
  - frequency_Hz: 4.53296
    magnitude: 1.01896
    phase_deg: -5.50981
    coherence: 0.999992
  - frequency_Hz: 4.63295
    magnitude: 1.01839
    phase_deg: -5.99598
    coherence: 0.999996
  - frequency_Hz: 4.73294
    magnitude: 1.01706
    phase_deg: -6.32261
    coherence: 0.999998
  - frequency_Hz: 4.83293
    magnitude: 1.0157
    phase_deg: -6.60001
    coherence: 0.999998
  - frequency_Hz: 4.93292
    magnitude: 1.01499
    phase_deg: -6.87077
    coherence: 0.999998
  stiffness_error_reduction_pct: 99.8221
  phase_error_reduction_pct: 90.2063
- id: ic-210-dc-6.5
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 210.0
  delay_ms: 6.5
  stiffness_error: 0.0128023
  phase_error: 0.0417202
  stiffness_deviation_max_pct: 2.20199
  stiffness_deviation_mean_pct: 0.839338
  phase_delay_max_deg: 2.91966
  phase_delay_mean_deg: 0.454766
  time_delay_mean_ms: 0.128743
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 1.00028
    phase_deg: 0.119276
    coherence: 1.0
  - frequency_Hz: 0.333306
    magnitude: 1.00039
    phase_deg: 0.138091
    coherence: 1.0
  - frequency_Hz: 0.433297
    magnitude: 0.99944
    phase_deg: 0.166504
    coherence: 1.0
  - frequency_Hz: 0.533289
    magnitude: 0.999902
    phase_deg: 0.152728
    coherence: 1.0
  - frequency_Hz: 0.633281
    magnitude: 1.00091
    phase_deg: 0.177326
    coherence: 1.0
  - frequency_Hz: 0.733272
    magnitude: 1.00034
    phase_deg: 0.269492
    coherence: 1.0
  - frequency_Hz: 0.833264
    magnitude: 1.00056
    phase_deg: 0.236264
    coherence: 1.0
  - frequency_Hz: 0.933256
    magnitude: 1.00166
    phase_deg: 0.310034
    coherence: 1.0
  - frequency_Hz: 1.03325
    magnitude: 1.00099
    phase_deg: 0.275326
    coherence: 1.0
  - frequency_Hz: 1.13324
    magnitude: 1.00183
    phase_deg: 0.353089
    coherence: 0.999999
  - frequency_Hz: 1.23323
    magnitude: 1.00246
    phase_deg: 0.326452
    coherence: 0.999999
  - frequency_Hz: 1.33322
    magnitude: 1.00203
    phase_deg: 0.318612
    coherence: 0.999998
  - frequency_Hz: 1.43321
    magnitude: 1.00232
    phase_deg: 0.334687
    coherence: 0.999999
  - frequency_Hz: 1.53321
    magnitude: 1.00314
    phase_deg: 0.363396
    coherence: 0.999999
  - frequency_Hz: 1.6332
    magnitude: 1.0035
    phase_deg: 0.336906
    coherence: 0.999999
  - frequency_Hz: 1.73319
    magnitude: 1.00385
    phase_deg: 0.330288
    coherence: 0.999998
  - frequency_Hz: 1.83318
    magnitude: 1.00415
    phase_deg: 0.308695
    coherence: 0.999998
  - frequency_Hz: 1.93317
    magnitude: 1.0047
    phase_deg: 0.290714
    coherence: 0.999998
  - frequency_Hz: 2.03316
    magnitude: 1.00563
    phase_deg: 0.252036
    coherence: 0.999998
  - frequency_Hz: 2.13316
    magnitude: 1.00589
    phase_deg: 0.259515
    coherence: 0.999997
  - frequency_Hz: 2.23315
    magnitude: 1.00551
    phase_deg: 0.20551
    coherence: 0.999999
  - frequency_Hz: 2.33314
    magnitude: 1.00648
    phase_deg: 0.12896
    coherence: 0.999998
  - frequency_Hz: 2.43313
    magnitude: 1.0077
    phase_deg: 0.112116
    coherence: 0.999997
  - frequency_Hz: 2.53312
    magnitude: 1.00729
    phase_deg: 0.0279907
    coherence: 0.999998
  - frequency_Hz: 2.63311
    magnitude: 1.00853
    phase_deg: -0.0043131
    coherence: 0.999998
  - frequency_Hz: 2.73311
    magnitude: 1.00839
    phase_deg: -0.139644
    coherence: 0.999997
  - frequency_Hz: 2.8331
    magnitude: 1.00899
    phase_deg: -0.184949
    coherence: 0.999997
  - frequency_Hz: 2.93309
    magnitude: 1.01036
    phase_deg: -0.286144
    coherence: 0.999997
  - frequency_Hz: 3.03308
    magnitude: 1.01047
    phase_deg: -0.415431
    coherence: 0.999997
  - frequency_Hz: 3.13307
    magnitude: 1.01094
    phase_deg: -0.500455
    coherence: 0.999995
  - frequency_Hz: 3.23306
    magnitude: 1.01134
    phase_deg: -0.637848
    coherence: 0.999994
  - frequency_Hz: 3.33306
    magnitude: 1.01215
    phase_deg: -0.756325
    coherence: 0.999994
  - frequency_Hz: 3.43305
    magnitude: 1.01269
    phase_deg: -0.894578
    coherence: 0.999994
  - frequency_Hz: 3.53304
    magnitude: 1.01365
    phase_deg: -1.02836
    coherence: 0.999991
  - frequency_Hz: 3.63303
    magnitude: 1.0147
    phase_deg: -1.18315
    coherence: 0.999994
  - frequency_Hz: 3.73302
    magnitude: 1.01448
    phase_deg: -1.34014
    coherence: 0.999995
  - frequency_Hz: 3.83301
    magnitude: 1.01449
    phase_deg: -1.55663
    coherence: 0.999997
  - frequency_Hz: 3.93301
    magnitude: 1.0171
    phase_deg: -1.77697
    coherence: 0.999993
  - frequency_Hz: 4.033
    magnitude: 1.01675
    phase_deg: -1.87404
    coherence: 0.999994
  - frequency_Hz: 4.13299
    magnitude: 1.01701
    phase_deg: -2.23973
    coherence: 0.999996
  - frequency_Hz: 4.23298
    magnitude: 1.0188
    phase_deg: -2.29905
    coherence: 0.999992
  - frequency_Hz: 4.33297
    magnitude: 1.01901
    phase_deg: -2.73692
    coherence: 0.999997
  - frequency_Hz: 4.43296
    magnitude: 1.01774
    phase_deg: -2.78716
    coherence: 0.999999
  - frequency_Hz: 4.53296
    magnitude: 1.02269
    phase_deg: -3.12031
    coherence: 0.999993
  - frequency_Hz: 4.63295
    magnitude: 1.02196
    phase_deg: -3.55504
    coherence: 0.999997
  - frequency_Hz: 4.73294
    magnitude: 1.02039
    phase_deg: -3.82903
    coherence: 0.999998
  - frequency_Hz: 4.83293
    magnitude: 1.01918
    phase_deg: -4.05882
    coherence: 0.999999
  - frequency_Hz: 4.93292
    magnitude: 1.01879
    phase_deg: -4.26044
    coherence: 0.999999
  stiffness_error_reduction_pct: 99.7148
  phase_error_reduction_pct: 97.9988
- id: ic-210-dc-8.0
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 210.0
  delay_ms: 8.0
  stiffness_error: 0.0211119
  phase_error: 0.0384045
  stiffness_deviation_max_pct: 2.67657
  stiffness_deviation_mean_pct: 1.08501
  phase_delay_max_deg: -1.48676
  phase_delay_mean_deg: -0.878387
  time_delay_mean_ms: -1.35006
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 1.00071
    phase_deg: 0.25
    coherence: 1.0
  - frequency_Hz: 0.333306
    magnitude: 1.00016
    phase_deg: 0.338632
    coherence: 1.0
  - frequency_Hz: 0.433297
    magnitude: 0.999341
    phase_deg: 0.400716
    coherence: 1.0
  - frequency_Hz: 0.533289
    magnitude: 1.00016
    phase_deg: 0.424783
    coherence: 1.0
  - frequency_Hz: 0.633281
    magnitude: 1.00114
    phase_deg: 0.534041
    coherence: 0.999999
  - frequency_Hz: 0.733272
    magnitude: 1.0007
    phase_deg: 0.672706
    coherence: 1.0
  - frequency_Hz: 0.833264
    magnitude: 1.00094
    phase_deg: 0.659234
    coherence: 0.999999
  - frequency_Hz: 0.933256
    magnitude: 1.00198
    phase_deg: 0.818476
    coherence: 0.999999
  - frequency_Hz: 1.03325
    magnitude: 1.00149
    phase_deg: 0.831277
    coherence: 0.999999
  - frequency_Hz: 1.13324
    magnitude: 1.00228
    phase_deg: 0.95483
    coherence: 0.999999
  - frequency_Hz: 1.23323
    magnitude: 1.00291
    phase_deg: 0.997078
    coherence: 0.999998
  - frequency_Hz: 1.33322
    magnitude: 1.00285
    phase_deg: 1.03258
    coherence: 0.999999
  - frequency_Hz: 1.43321
    magnitude: 1.00316
    phase_deg: 1.10457
    coherence: 0.999999
  - frequency_Hz: 1.53321
    magnitude: 1.0038
    phase_deg: 1.18494
    coherence: 0.999999
  - frequency_Hz: 1.6332
    magnitude: 1.00457
    phase_deg: 1.22934
    coherence: 0.999998
  - frequency_Hz: 1.73319
    magnitude: 1.00505
    phase_deg: 1.25191
    coherence: 0.999999
  - frequency_Hz: 1.83318
    magnitude: 1.00524
    phase_deg: 1.29954
    coherence: 0.999998
  - frequency_Hz: 1.93317
    magnitude: 1.00631
    phase_deg: 1.33755
    coherence: 0.999998
  - frequency_Hz: 2.03316
    magnitude: 1.00687
    phase_deg: 1.33053
    coherence: 0.999998
  - frequency_Hz: 2.13316
    magnitude: 1.00748
    phase_deg: 1.39037
    coherence: 0.999996
  - frequency_Hz: 2.23315
    magnitude: 1.00755
    phase_deg: 1.40231
    coherence: 0.999998
  - frequency_Hz: 2.33314
    magnitude: 1.00851
    phase_deg: 1.36385
    coherence: 0.999998
  - frequency_Hz: 2.43313
    magnitude: 1.00984
    phase_deg: 1.41899
    coherence: 0.999997
  - frequency_Hz: 2.53312
    magnitude: 1.00971
    phase_deg: 1.37854
    coherence: 0.999997
  - frequency_Hz: 2.63311
    magnitude: 1.01134
    phase_deg: 1.39794
    coherence: 0.999997
  - frequency_Hz: 2.73311
    magnitude: 1.01123
    phase_deg: 1.30585
    coherence: 0.999998
  - frequency_Hz: 2.8331
    magnitude: 1.01198
    phase_deg: 1.32996
    coherence: 0.999996
  - frequency_Hz: 2.93309
    magnitude: 1.01332
    phase_deg: 1.26249
    coherence: 0.999997
  - frequency_Hz: 3.03308
    magnitude: 1.01335
    phase_deg: 1.20507
    coherence: 0.999997
  - frequency_Hz: 3.13307
    magnitude: 1.01434
    phase_deg: 1.14537
    coherence: 0.999996
  - frequency_Hz: 3.23306
    magnitude: 1.01485
    phase_deg: 1.08626
    coherence: 0.999995
  - frequency_Hz: 3.33306
    magnitude: 1.01569
    phase_deg: 1.01183
    coherence: 0.999995
  - frequency_Hz: 3.43305
    magnitude: 1.01691
    phase_deg: 0.926498
    coherence: 0.999995
  - frequency_Hz: 3.53304
    magnitude: 1.01779
    phase_deg: 0.829501
    coherence: 0.999994
  - frequency_Hz: 3.63303
    magnitude: 1.01866
    phase_deg: 0.730089
    coherence: 0.999993
  - frequency_Hz: 3.73302
    magnitude: 1.01884
    phase_deg: 0.633277
    coherence: 0.999995
  - frequency_Hz: 3.83301
    magnitude: 1.01907
    phase_deg: 0.437376
    coherence: 0.999998
  - frequency_Hz: 3.93301
    magnitude: 1.02181
    phase_deg: 0.282293
    coherence: 0.999993
  - frequency_Hz: 4.033
    magnitude: 1.02109
    phase_deg: 0.249246
    coherence: 0.999995
  - frequency_Hz: 4.13299
    magnitude: 1.02208
    phase_deg: -0.0853923
    coherence: 0.999997
  - frequency_Hz: 4.23298
    magnitude: 1.02357
    phase_deg: -0.0700184
    coherence: 0.999994
  - frequency_Hz: 4.33297
    magnitude: 1.02422
    phase_deg: -0.461497
    coherence: 0.999997
  - frequency_Hz: 4.43296
    magnitude: 1.02284
    phase_deg: -0.494056
    coherence: 0.999998
  - frequency_Hz: 4.53296
    magnitude: 1.02795
    phase_deg: -0.740601
    coherence: 0.999994
  - frequency_Hz: 4.63295
    magnitude: 1.02719
    phase_deg: -1.11185
    coherence: 0.999998
  - frequency_Hz: 4.73294
    magnitude: 1.02564
    phase_deg: -1.35996
    coherence: 0.999999
  - frequency_Hz: 4.83293
    magnitude: 1.02491
    phase_deg: -1.56072
    coherence: 0.999999
  - frequency_Hz: 4.93292
    magnitude: 1.0243
    phase_deg: -1.70941
    coherence: 1.0
  stiffness_error_reduction_pct: 99.5296
  phase_error_reduction_pct: 98.1579
- id: ic-210-dc-9.5
  virtual_stiffness_N_per_mm: 400.0
  inertia_mass_kg: 210.0
  delay_ms: 9.5
  stiffness_error: 0.0350203
  phase_error: 0.189534
  stiffness_deviation_max_pct: 3.41898
  stiffness_deviation_mean_pct: 1.4044
  phase_delay_max_deg: -2.93647
  phase_delay_mean_deg: -2.20095
  time_delay_mean_ms: -2.81616
  g_ff_over_k_virt:
  - frequency_Hz: 0.233314
    magnitude: 1.00093
    phase_deg: 0.398759
    coherence: 1.0
  - frequency_Hz: 0.333306
    magnitude: 1.00016
    phase_deg: 0.539452
    coherence: 0.999999
  - frequency_Hz: 0.433297
    magnitude: 0.99967
    phase_deg: 0.649809
    coherence: 1.0
  - frequency_Hz: 0.533289
    magnitude: 1.00009
    phase_deg: 0.708624
    coherence: 1.0
  - frequency_Hz: 0.633281
    magnitude: 1.00157
    phase_deg: 0.867764
    coherence: 0.999999
  - frequency_Hz: 0.733272
    magnitude: 1.00094
    phase_deg: 1.05972
    coherence: 1.0
  - frequency_Hz: 0.833264
    magnitude: 1.00164
    phase_deg: 1.10926
    coherence: 0.999999
  - frequency_Hz: 0.933256
    magnitude: 1.0022
    phase_deg: 1.3249
    coherence: 0.999998
  - frequency_Hz: 1.03325
    magnitude: 1.00238
    phase_deg: 1.37764
    coherence: 0.999999
  - frequency_Hz: 1.13324
    magnitude: 1.0028
    phase_deg: 1.57066
    coherence: 0.999999
  - frequency_Hz: 1.23323
    magnitude: 1.00409
    phase_deg: 1.66265
    coherence: 0.999998
  - frequency_Hz: 1.33322
    magnitude: 1.00344
    phase_deg: 1.72032
    coherence: 0.999999
  - frequency_Hz: 1.43321
    magnitude: 1.00434
    phase_deg: 1.89164
    coherence: 0.999999
  - frequency_Hz: 1.53321
    magnitude: 1.00501
    phase_deg: 2.01165
    coherence: 0.999999
  - frequency_Hz: 1.6332
    magnitude: 1.00591
    phase_deg: 2.08929
    coherence: 0.999998
  - frequency_Hz: 1.73319
    magnitude: 1.00641
    phase_deg: 2.17903
    coherence: 0.999997
  - frequency_Hz: 1.83318
    magnitude: 1.0072
    phase_deg: 2.27487
    coherence: 0.999998
  - frequency_Hz: 1.93317
    magnitude: 1.0083
    phase_deg: 2.34871
    coherence: 0.999998
  - frequency_Hz: 2.03316
    magnitude: 1.00916
    phase_deg: 2.42827
    coherence: 0.999999
  - frequency_Hz: 2.13316
    magnitude: 1.0098
    phase_deg: 2.53461
    coherence: 0.999997
  - frequency_Hz: 2.23315
    magnitude: 1.01011
    phase_deg: 2.58546
    coherence: 0.999997
  - frequency_Hz: 2.33314
    magnitude: 1.01131
    phase_deg: 2.5736
    coherence: 0.999997
  - frequency_Hz: 2.43313
    magnitude: 1.0125
    phase_deg: 2.70195
    coherence: 0.999997
  - frequency_Hz: 2.53312
    magnitude: 1.01248
    phase_deg: 2.71536
    coherence: 0.999998
  - frequency_Hz: 2.63311
    magnitude: 1.01452
    phase_deg: 2.76596
    coherence: 0.999997
  - frequency_Hz: 2.73311
    magnitude: 1.01458
    phase_deg: 2.76142
    coherence: 0.999997
  - frequency_Hz: 2.8331
    magnitude: 1.01524
    phase_deg: 2.84276
    coherence: 0.999996
  - frequency_Hz: 2.93309
    magnitude: 1.01713
    phase_deg: 2.83077
    coherence: 0.999996
  - frequency_Hz: 3.03308
    magnitude: 1.01765
    phase_deg: 2.79285
    coherence: 0.999996
  - frequency_Hz: 3.13307
    magnitude: 1.01844
    phase_deg: 2.79034
    coherence: 0.999995
  - frequency_Hz: 3.23306
    magnitude: 1.01941
    phase_deg: 2.78022
    coherence: 0.999996
  - frequency_Hz: 3.33306
    magnitude: 1.02063
    phase_deg: 2.75363
    coherence: 0.999995
  - frequency_Hz: 3.43305
    magnitude: 1.02204
    phase_deg: 2.71747
    coherence: 0.999995
  - frequency_Hz: 3.53304
    magnitude: 1.02297
    phase_deg: 2.68354
    coherence: 0.999994
  - frequency_Hz: 3.63303
    magnitude: 1.02365
    phase_deg: 2.63892
    coherence: 0.999993
  - frequency_Hz: 3.73302
    magnitude: 1.02427
    phase_deg: 2.58906
    coherence: 0.999995
  - frequency_Hz: 3.83301
    magnitude: 1.02482
    phase_deg: 2.42577
    coherence: 0.999997
  - frequency_Hz: 3.93301
    magnitude: 1.02741
    phase_deg: 2.32968
    coherence: 0.999994
  - frequency_Hz: 4.033
    magnitude: 1.02729
    phase_deg: 2.34338
    coherence: 0.999993
  - frequency_Hz: 4.13299
    magnitude: 1.02826
    phase_deg: 2.06413
    coherence: 0.999997
  - frequency_Hz: 4.23298
    magnitude: 1.03015
    phase_deg: 2.1261
    coherence: 0.999993
  - frequency_Hz: 4.33297
    magnitude: 1.03107
    phase_deg: 1.77632
    coherence: 0.999998
  - frequency_Hz: 4.43296
    magnitude: 1.02978
    phase_deg: 1.81409
    coherence: 0.999999
  - frequency_Hz: 4.53296
    magnitude: 1.03467
    phase_deg: 1.60775
    coherence: 0.999996
  - frequency_Hz: 4.63295
    magnitude: 1.03439
    phase_deg: 1.25894
    coherence: 0.999998
  - frequency_Hz: 4.73294
    magnitude: 1.03306
    phase_deg: 1.08482
    coherence: 0.999999
  - frequency_Hz: 4.83293
    magnitude: 1.03215
    phase_deg: 0.945725
    coherence: 1.0
  - frequency_Hz: 4.93292
    magnitude: 1.03158
    phase_deg: 0.874863
    coherence: 1.0
  stiffness_error_reduction_pct: 99.2197
  phase_error_reduction_pct: 90.9088
feedback_sweeps:
- id: feedback
  amplitude_N: 500.0
  offset_N: 100.0
  threshold_N: 25.0
  measured:
    mean_pct: 30.0974
    max_pct: 52.662
    peaks: 152
  simulated_without_pvc:
    mean_pct: 29.4102
    max_pct: 51.867
    peaks: 152
  simulated_with_pvc:
    mean_pct: 1.10544
    max_pct: 2.5668
    peaks: 152
  resonance_Hz: 2.8331
  resonance_gain: 1.52281
  bench_fit:
    fitted:
      steering_stiffness_N_per_mm:
        value: 98.7271
        std: 0.266741
      steering_damping_N_s_per_mm:
        value: 4.1543
        std: 0.0117061
    misfit_rms_rel: 0.019655
    correlations: {}
  g_fb:
  - frequency_Hz: 0.233314
    magnitude: 0.995344
    phase_deg: -1.97813
    coherence: 0.99996
  - frequency_Hz: 0.333306
    magnitude: 1.01831
    phase_deg: -1.9122
    coherence: 0.999951
  - frequency_Hz: 0.433297
    magnitude: 1.0368
    phase_deg: -1.00886
    coherence: 0.999961
  - frequency_Hz: 0.533289
    magnitude: 1.02679
    phase_deg: -0.151784
    coherence: 0.999947
  - frequency_Hz: 0.633281
    magnitude: 1.01212
    phase_deg: -1.70972
    coherence: 0.999784
  - frequency_Hz: 0.733272
    magnitude: 1.05781
    phase_deg: -2.6651
    coherence: 0.999762
  - frequency_Hz: 0.833264
    magnitude: 1.05081
    phase_deg: -1.46631
    coherence: 0.999799
  - frequency_Hz: 0.933256
    magnitude: 1.07482
    phase_deg: -3.70393
    coherence: 0.999523
  - frequency_Hz: 1.03325
    magnitude: 1.07974
    phase_deg: -2.75321
    coherence: 0.999668
  - frequency_Hz: 1.13324
    magnitude: 1.11693
    phase_deg: -4.36922
    coherence: 0.999574
  - frequency_Hz: 1.23323
    magnitude: 1.11431
    phase_deg: -5.0844
    coherence: 0.999249
  - frequency_Hz: 1.33322
    magnitude: 1.14008
    phase_deg: -5.19855
    coherence: 0.9995
  - frequency_Hz: 1.43321
    magnitude: 1.17322
    phase_deg: -6.30561
    coherence: 0.999616
  - frequency_Hz: 1.53321
    magnitude: 1.19557
    phase_deg: -7.60558
    coherence: 0.999459
  - frequency_Hz: 1.6332
    magnitude: 1.21773
    phase_deg: -8.83225
    coherence: 0.999238
  - frequency_Hz: 1.73319
    magnitude: 1.24198
    phase_deg: -10.0205
    coherence: 0.999179
  - frequency_Hz: 1.83318
    magnitude: 1.26814
    phase_deg: -11.3674
    coherence: 0.99922
  - frequency_Hz: 1.93317
    magnitude: 1.29323
    phase_deg: -12.9902
    coherence: 0.999388
  - frequency_Hz: 2.03316
    magnitude: 1.32214
    phase_deg: -14.9476
    coherence: 0.999493
  - frequency_Hz: 2.13316
    magnitude: 1.36053
    phase_deg: -16.9303
    coherence: 0.999178
  - frequency_Hz: 2.23315
    magnitude: 1.39092
    phase_deg: -18.3083
    coherence: 0.998936
  - frequency_Hz: 2.33314
    magnitude: 1.39882
    phase_deg: -20.6714
    coherence: 0.999269
  - frequency_Hz: 2.43313
    magnitude: 1.44387
    phase_deg: -23.5419
    coherence: 0.999109
  - frequency_Hz: 2.53312
    magnitude: 1.45411
    phase_deg: -25.1118
    coherence: 0.999105
  - frequency_Hz: 2.63311
    magnitude: 1.48778
    phase_deg: -28.6709
    coherence: 0.999076
  - frequency_Hz: 2.73311
    magnitude: 1.48519
    phase_deg: -30.7236
    coherence: 0.998932
  - frequency_Hz: 2.8331
    magnitude: 1.52281
    phase_deg: -33.608
    coherence: 0.999237
  - frequency_Hz: 2.93309
    magnitude: 1.52022
    phase_deg: -37.1103
    coherence: 0.998992
  - frequency_Hz: 3.03308
    magnitude: 1.51224
    phase_deg: -39.7865
    coherence: 0.998566
  - frequency_Hz: 3.13307
    magnitude: 1.51619
    phase_deg: -42.5591
    coherence: 0.998581
  - frequency_Hz: 3.23306
    magnitude: 1.51383
    phase_deg: -45.6428
    coherence: 0.998812
  - frequency_Hz: 3.33306
    magnitude: 1.50155
    phase_deg: -48.7602
    coherence: 0.998963
  - frequency_Hz: 3.43305
    magnitude: 1.48475
    phase_deg: -51.8947
    coherence: 0.998872
  - frequency_Hz: 3.53304
    magnitude: 1.46426
    phase_deg: -54.9759
    coherence: 0.998529
  - frequency_Hz: 3.63303
    magnitude: 1.44619
    phase_deg: -57.8144
    coherence: 0.998101
  - frequency_Hz: 3.73302
    magnitude: 1.42137
    phase_deg: -59.9561
    coherence: 0.998459
  - frequency_Hz: 3.83301
    magnitude: 1.3694
    phase_deg: -62.3155
    coherence: 0.999599
  - frequency_Hz: 3.93301
    magnitude: 1.33706
    phase_deg: -66.209
    coherence: 0.999082
  - frequency_Hz: 4.033
    magnitude: 1.33621
    phase_deg: -67.5669
    coherence: 0.998552
  - frequency_Hz: 4.13299
    magnitude: 1.25431
    phase_deg: -70.0167
    coherence: 0.999748
  - frequency_Hz: 4.23298
    magnitude: 1.27195
    phase_deg: -72.4593
    coherence: 0.998693
  - frequency_Hz: 4.33297
    magnitude: 1.18135
    phase_deg: -74.692
    coherence: 0.999747
  - frequency_Hz: 4.43296
    magnitude: 1.18873
    phase_deg: -74.5879
    coherence: 0.999573
  - frequency_Hz: 4.53296
    magnitude: 1.15526
    phase_deg: -79.4497
    coherence: 0.999258
  - frequency_Hz: 4.63295
    magnitude: 1.08145
    phase_deg: -80.5317
    coherence: 0.999815
  - frequency_Hz: 4.73294
    magnitude: 1.04538
    phase_deg: -80.4283
    coherence: 0.999966
  - frequency_Hz: 4.83293
    magnitude: 1.02739
    phase_deg: -80.5137
    coherence: 0.999994
  - frequency_Hz: 4.93292
    magnitude: 1.02132
    phase_deg: -80.9847
    coherence: 0.99999
- id: feedback-pvc
  amplitude_N: 500.0
  offset_N: 100.0
  threshold_N: 25.0
  measured:
    mean_pct: 1.37247
    max_pct: 5.286
    peaks: 152
  simulated_without_pvc:
    mean_pct: 29.3133
    max_pct: 51.7578
    peaks: 152
  simulated_with_pvc:
    mean_pct: 1.10496
    max_pct: 2.57013
    peaks: 152
  resonance_Hz: 2.8331
  resonance_gain: 1.52721
  bench_fit:
    fitted:
      steering_stiffness_N_per_mm:
        value: 98.5845
        std: 0.307347
      steering_damping_N_s_per_mm:
        value: 4.15715
        std: 0.0134934
    misfit_rms_rel: 0.0226218
    correlations: {}
  g_fb:
  - frequency_Hz: 0.233314
    magnitude: 0.995748
    phase_deg: -1.94964
    coherence: 0.999956
  - frequency_Hz: 0.333306
    magnitude: 1.01964
    phase_deg: -1.88602
    coherence: 0.999954
  - frequency_Hz: 0.433297
    magnitude: 1.03682
    phase_deg: -1.02695
    coherence: 0.999958
  - frequency_Hz: 0.533289
    magnitude: 1.02772
    phase_deg: -0.137055
    coherence: 0.999951
  - frequency_Hz: 0.633281
    magnitude: 1.0134
    phase_deg: -1.76234
    coherence: 0.999779
  - frequency_Hz: 0.733272
    magnitude: 1.0587
    phase_deg: -2.65905
    coherence: 0.999762
  - frequency_Hz: 0.833264
    magnitude: 1.05117
    phase_deg: -1.44532
    coherence: 0.999794
  - frequency_Hz: 0.933256
    magnitude: 1.07447
    phase_deg: -3.73844
    coherence: 0.999499
  - frequency_Hz: 1.03325
    magnitude: 1.07922
    phase_deg: -2.73221
    coherence: 0.99962
  - frequency_Hz: 1.13324
    magnitude: 1.11758
    phase_deg: -4.38066
    coherence: 0.999471
  - frequency_Hz: 1.23323
    magnitude: 1.11455
    phase_deg: -5.15139
    coherence: 0.999106
  - frequency_Hz: 1.33322
    magnitude: 1.1405
    phase_deg: -5.1482
    coherence: 0.999398
  - frequency_Hz: 1.43321
    magnitude: 1.17372
    phase_deg: -6.3266
    coherence: 0.999494
  - frequency_Hz: 1.53321
    magnitude: 1.19709
    phase_deg: -7.67966
    coherence: 0.999268
  - frequency_Hz: 1.6332
    magnitude: 1.21718
    phase_deg: -8.84211
    coherence: 0.998984
  - frequency_Hz: 1.73319
    magnitude: 1.24184
    phase_deg: -10.0576
    coherence: 0.998835
  - frequency_Hz: 1.83318
    magnitude: 1.26811
    phase_deg: -11.3452
    coherence: 0.998888
  - frequency_Hz: 1.93317
    magnitude: 1.29221
    phase_deg: -12.9747
    coherence: 0.999075
  - frequency_Hz: 2.03316
    magnitude: 1.32059
    phase_deg: -15.0702
    coherence: 0.999072
  - frequency_Hz: 2.13316
    magnitude: 1.36104
    phase_deg: -17.027
    coherence: 0.998666
  - frequency_Hz: 2.23315
    magnitude: 1.39244
    phase_deg: -18.2051
    coherence: 0.99831
  - frequency_Hz: 2.33314
    magnitude: 1.3939
    phase_deg: -20.6143
    coherence: 0.998659
  - frequency_Hz: 2.43313
    magnitude: 1.44742
    phase_deg: -23.7373
    coherence: 0.998386
  - frequency_Hz: 2.53312
    magnitude: 1.44943
    phase_deg: -24.8951
    coherence: 0.998369
  - frequency_Hz: 2.63311
    magnitude: 1.48964
    phase_deg: -28.889
    coherence: 0.998258
  - frequency_Hz: 2.73311
    magnitude: 1.47802
    phase_deg: -30.5727
    coherence: 0.998015
  - frequency_Hz: 2.8331
    magnitude: 1.52721
    phase_deg: -33.4754
    coherence: 0.998355
  - frequency_Hz: 2.93309
    magnitude: 1.51872
    phase_deg: -37.3654
    coherence: 0.997945
  - frequency_Hz: 3.03308
    magnitude: 1.50517
    phase_deg: -39.8503
    coherence: 0.997271
  - frequency_Hz: 3.13307
    magnitude: 1.51151
    phase_deg: -42.4723
    coherence: 0.997254
  - frequency_Hz: 3.23306
    magnitude: 1.51236
    phase_deg: -45.5909
    coherence: 0.997589
  - frequency_Hz: 3.33306
    magnitude: 1.50047
    phase_deg: -48.833
    coherence: 0.997806
  - frequency_Hz: 3.43305
    magnitude: 1.48042
    phase_deg: -52.0067
    coherence: 0.9978
  - frequency_Hz: 3.53304
    magnitude: 1.46118
    phase_deg: -55.1733
    coherence: 0.997243
  - frequency_Hz: 3.63303
    magnitude: 1.44564
    phase_deg: -57.9816
    coherence: 0.996727
  - frequency_Hz: 3.73302
    magnitude: 1.42324
    phase_deg: -59.8825
    coherence: 0.997294
  - frequency_Hz: 3.83301
    magnitude: 1.3643
    phase_deg: -62.078
    coherence: 0.99912
  - frequency_Hz: 3.93301
    magnitude: 1.33229
    phase_deg: -66.5165
    coherence: 0.998447
  - frequency_Hz: 4.033
    magnitude: 1.3426
    phase_deg: -67.49
    coherence: 0.997689
  - frequency_Hz: 4.13299
    magnitude: 1.24548
    phase_deg: -70.0178
    coherence: 0.999562
  - frequency_Hz: 4.23298
    magnitude: 1.27841
    phase_deg: -72.5336
    coherence: 0.998094
  - frequency_Hz: 4.33297
    magnitude: 1.17531
    phase_deg: -74.7719
    coherence: 0.999647
  - frequency_Hz: 4.43296
    magnitude: 1.19165
    phase_deg: -74.335
    coherence: 0.999393
  - frequency_Hz: 4.53296
    magnitude: 1.15693
    phase_deg: -79.715
    coherence: 0.999149
  - frequency_Hz: 4.63295
    magnitude: 1.07842
    phase_deg: -80.6265
    coherence: 0.999799
  - frequency_Hz: 4.73294
    magnitude: 1.04249
    phase_deg: -80.4059
    coherence: 0.99996
  - frequency_Hz: 4.83293
    magnitude: 1.02614
    phase_deg: -80.4766
    coherence: 0.999993
  - frequency_Hz: 4.93292
    magnitude: 1.01922
    phase_deg: -80.8579
    coherence: 0.999992
bench_model:
  experiment: uncompensated
  fitted:
    moving_mass_kg:
      value: 202.348
      std: 174.3
    loop_frequency_Hz:
      value: 158.633
      std: 1109340.0
    loop_damping:
      value: 1.81991
      std: 10747.2
    delay_ms:
      value: 1.8385
      std: 3972.19
  misfit_rms_rel: 0.0135411
  correlations:
    moving_mass~loop_frequency: 0.998051
    moving_mass~loop_damping: 0.998029
    moving_mass~delay: 0.998164
    loop_frequency~loop_damping: 1.0
    loop_frequency~delay: 0.999998
    loop_damping~delay: 0.999998
  parameters:
    moving_mass_kg: 202.348
    loop_frequency_Hz: 158.633
    loop_damping: 1.81991
    delay_ms: 1.8385
    steering_stiffness_N_per_mm: 100.0
    steering_damping_N_s_per_mm: 1.5
    ratio_mm_per_rad: 8.0
    gimbal_error: 0.03
    gimbal_phase_deg: 0.0
    progressive_mm_per_rad3: 0.0
    controller_period_us: 125.0
    ic_filter_T_D_ms: 1.25
    ic_filter_K_D: 1.0
  structure_selection:
    chosen: second-order
    method: held-out frequency bands (4), the fewest parameters within 10 % of the best held-out misfit
    plausible:
    - second-order
    - delay and lag
    - second-order, gain
    - feed-forward + PI
    - second-order, gain + frame
    structures:
    - name: second-order
      misfit: 0.0135411
      heldout_misfit: 0.0135472
      mass_kg: 202.809
      delay_ms: 7.24056
    - name: delay and lag
      misfit: 0.0135332
      heldout_misfit: 0.0135492
      mass_kg: 202.837
      delay_ms: 7.24234
    - name: second-order, gain
      misfit: 0.0135332
      heldout_misfit: 0.0135491
      mass_kg: 202.838
      delay_ms: 7.24242
    - name: feed-forward + PI
      misfit: 0.013528
      heldout_misfit: 0.0139802
      mass_kg: 185.737
      delay_ms: 6.62159
    - name: second-order, gain + frame
      misfit: 0.0135333
      heldout_misfit: 0.0135536
      mass_kg: 202.813
      delay_ms: 7.24173
criteria:
  band_Hz:
  - 0.5
  - 4.5
  stiffness_error: sum over FFT bins of (|G_FF|/k_virt - 1)^2
  phase_error: sum over FFT bins of (arg G_FF)^2, rad^2
  delay_table: per breakpoint, bins within +-0.25 Hz
notes: []
