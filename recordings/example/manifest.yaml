# simulated by steerid 0.1.0 from example-model.yaml and example-plan.yaml
format: steerid/1
name: steerid-example-gcart-like
rig:
  encoder_counts_per_rev: 4096
  voltage_limit_V: 24.0
  motor_resistance_ohm: 2.0
  gear_ratio: 5.0
experiments:
- file: motor/speed-sweep.csv
  kind: speed-vs-voltage
  id: speed-sweep
- file: motor/generator.csv
  kind: generator
  id: generator
- file: motor/torque-arm.csv
  kind: torque-arm
  id: torque-arm
  arm_length_m: 0.05
- file: motor/breakaway-1.csv
  kind: breakaway
  id: breakaway-1
- file: motor/breakaway-2.csv
  kind: breakaway
  id: breakaway-2
- file: motor/breakaway-3.csv
  kind: breakaway
  id: breakaway-3
- file: motor/steps/step-02p0V-1.csv
  kind: motor-step
  id: step-02p0V-1
- file: motor/steps/step-02p0V-2.csv
  kind: motor-step
  id: step-02p0V-2
- file: motor/steps/step-04p0V-1.csv
  kind: motor-step
  id: step-04p0V-1
- file: motor/steps/step-04p0V-2.csv
  kind: motor-step
  id: step-04p0V-2
- file: motor/steps/step-06p0V-1.csv
  kind: motor-step
  id: step-06p0V-1
- file: motor/steps/step-06p0V-2.csv
  kind: motor-step
  id: step-06p0V-2
- file: motor/steps/step-08p0V-1.csv
  kind: motor-step
  id: step-08p0V-1
- file: motor/steps/step-08p0V-2.csv
  kind: motor-step
  id: step-08p0V-2
- file: motor/steps/step-10p0V-1.csv
  kind: motor-step
  id: step-10p0V-1
- file: motor/steps/step-10p0V-2.csv
  kind: motor-step
  id: step-10p0V-2
- file: motor/steps/step-12p0V-1.csv
  kind: motor-step
  id: step-12p0V-1
- file: motor/steps/step-12p0V-2.csv
  kind: motor-step
  id: step-12p0V-2
- file: motor/steps/step-14p0V-1.csv
  kind: motor-step
  id: step-14p0V-1
- file: motor/steps/step-14p0V-2.csv
  kind: motor-step
  id: step-14p0V-2
- file: motor/steps/step-16p0V-1.csv
  kind: motor-step
  id: step-16p0V-1
- file: motor/steps/step-16p0V-2.csv
  kind: motor-step
  id: step-16p0V-2
- file: motor/steps/step-18p0V-1.csv
  kind: motor-step
  id: step-18p0V-1
- file: motor/steps/step-18p0V-2.csv
  kind: motor-step
  id: step-18p0V-2
- file: motor/steps/step-20p0V-1.csv
  kind: motor-step
  id: step-20p0V-1
- file: motor/steps/step-20p0V-2.csv
  kind: motor-step
  id: step-20p0V-2
- file: loaded/ol-04V.csv
  kind: open-loop-step
  id: ol-04V
- file: loaded/ol-06V.csv
  kind: open-loop-step
  id: ol-06V
- file: loaded/ol-09V.csv
  kind: open-loop-step
  id: ol-09V
- file: loaded/ol-12V.csv
  kind: open-loop-step
  id: ol-12V
- file: loaded/ol-16V.csv
  kind: open-loop-step
  id: ol-16V
- file: loaded/ol-20V.csv
  kind: open-loop-step
  id: ol-20V
- file: loaded/ol-mixed.csv
  kind: open-loop-step
  id: ol-mixed
- file: loaded/loaded-breakaway.csv
  kind: loaded-breakaway
  id: loaded-breakaway
- file: loaded/closed-loop.csv
  kind: closed-loop
  id: closed-loop
  controller:
    kp: 1.5
    ki: 1.0
    kd: 0.1
    rate_hz: 20
