# A 1.8 m, 75 kg person in the sagittal plane (docs/human.md): foot, shank, thigh and
# head-arms-trunk from Winter's anthropometric table, the foot on a heel and a toe contact, a
# stop at the knee's full extension. Joint PD controllers hold a relaxed stance (knee 0.05 rad
# bent) while the platform translates backwards 5 cm in half a second; the person sways and
# recovers without lifting a heel or a toe.
name: human-sagittal
description: "A person from Winter's table standing on a platform that translates 5 cm"
model:
  builtin: human-sagittal
  parameters: {height: 1.8, mass: 75}
base:
  x:
    mode: prescribed
    profile: {type: smooth_ramp, from: 0, to: -0.05, start: 0.5, duration: 0.5}
controller:
  type: linear
  gains:
    - {actuator: ankle_torque, coordinate: ankle, kp: 1500, kd: 300}
    - {actuator: knee_torque, coordinate: knee, kp: 1500, kd: 100}
    - {actuator: hip_torque, coordinate: hip, kp: 1000, kd: 100}
  reference: {ankle: -0.05, knee: 0.05, hip: -0.02}
initial:
  q: {ankle: -0.05, knee: 0.05, hip: -0.02}
simulation:
  end_time: 5
  output_interval: 0.01
