# The published IDIM-LS parameters of the EMPS benchmark (recordings/emps/PROVENANCE.md), in
# model.yaml's schema so that `steerid batch` can check a refit against them.
load:
  J:  {value: 95.1089, unit: kg}
  b:  {value: 203.5034, unit: N_s_per_m}
  Tc: {value: 20.3935, unit: N}
