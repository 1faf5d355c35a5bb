# A 1.8 m, 75 kg person in the frontal plane (docs/human.md): head-arms-trunk, two straight legs,
# two feet each on its lateral and medial edge, from Winter's table. Hip (ab- and adduction) and
# ankle (inversion and eversion) PD controllers hold the stance while the platform rolls 2
# degrees, its +x side (the person's left) down, over one second, as a ship's deck rolls: the
# weight shifts onto the left foot (about 500 N of the 736) and both feet stay flat.
name: human-frontal
description: "A person in the frontal plane standing on a platform that rolls 2 degrees"
model:
  builtin: human-frontal
  parameters: {height: 1.8, mass: 75}
base:
  tilt:
    mode: prescribed
    profile: {type: smooth_ramp, from: 0, to: -0.035, start: 0.5, duration: 1}
controller:
  type: linear
  gains:
    - {actuator: left_hip_torque, coordinate: left_hip, kp: 2000, kd: 400}
    - {actuator: right_hip_torque, coordinate: right_hip, kp: 2000, kd: 400}
    - {actuator: left_ankle_torque, coordinate: left_ankle, kp: 400, kd: 40}
    - {actuator: right_ankle_torque, coordinate: right_ankle, kp: 400, kd: 40}
simulation:
  end_time: 6
  output_interval: 0.01
