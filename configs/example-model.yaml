# Generating model of the shipped example set (recordings/example), G-CART-like rig:
# a 20 V brushed PM motor drives the steering column through a 5:1 chain, 1024-cycle
# encoder (4096 counts per motor revolution after x4 decoding), logs at 200 Hz.
# Primary constants only; K and tau follow from them:
#   K   = kt / (R b + kt kg)   = 15.0 rad/s per V
#   tau = Jm R / (R b + kt kg) = 0.030 s
# The drive delivers at most 5 A (G-CART: 5 A continuous): the effect that lets a base
# model match at 6 V but not at 20 V (start current 20 V / 2 ohm = 10 A).
motor:
  kt:  {value: 0.06,   unit: N_m_per_A}
  kg:  {value: 0.06,   unit: V_s_per_rad}
  R:   {value: 2.0,    unit: ohm}
  Jm:  {value: 6.0e-5, unit: kg_m2}
  b:   {value: 2.0e-4, unit: N_m_s_per_rad}
  Tcf: {value: 0.02,   unit: N_m}
gear_ratio: 5.0
load:                     # steering-column side
  J:  {value: 0.05, unit: kg_m2}
  b:  {value: 0.05, unit: N_m_s_per_rad}
  Tc: {value: 0.40, unit: N_m}
extensions:
  - name: current-limit
    parameters: {current_limit: 5.0}
