# Balance strategies (docs/human.md): the hip strategy. The ankle is passive, with the stiffness
# and damping of Peterka's fits (40.5 N m/rad, 68.8 N m s/rad): far below m g h, it cannot hold
# the body alone. The knee is held stiff, and the hip torque is a state feedback designed by
# `sepdyn analyze --design lqr --actuators hip_torque` (Q = I, R = 1e-4 I) about the stance
# below. The platform translates 2 cm backwards in half a second; the hip takes about 0.7 of the
# torques' changes.
description: "Hip strategy: a passive ankle, the hip torque (LQR) balances a 2 cm platform translation"
name: strategy-hip
model:
  builtin: human-sagittal
  parameters: {height: 1.8, mass: 75}
base:
  x:
    mode: prescribed
    profile: {type: smooth_ramp, from: 0, to: -0.02, start: 0.5, duration: 0.5}
controller:
  - type: linear
    gains:
      - {actuator: ankle_torque, coordinate: ankle, kp: 40.5, kd: 68.8}
      - {actuator: knee_torque, coordinate: knee, kp: 3000, kd: 200}
    reference: {ankle: -0.05, knee: 0.05, hip: -0.02}
  - type: linear
    gains:
      - actuator: hip_torque
        coordinate: ankle
        kp: 26041.105930953563
        kd: 8050.9363109717924
      - actuator: hip_torque
        coordinate: knee
        kp: 13370.792077607803
        kd: 5061.0758323773553
      - actuator: hip_torque
        coordinate: hip
        kp: 6209.2140939944329
        kd: 2311.0237251916033
    reference:
      foot_x: 0
      foot_y: 0
      foot_angle: 0
      ankle: -0.022105297011665252
      knee: 0.052610674291137437
      hip: -0.030505377279424623
initial:
  q: {ankle: -0.022105297011665252, knee: 0.052610674291137437, hip: -0.030505377279424623, foot_x: 0, foot_y: 0, foot_angle: 0}
simulation:
  end_time: 5
  output_interval: 0.01
  # a lost heel or toe ends the run: the controllers assume a flat foot
  stop_when: [{column: heel.normal, below: 1}, {column: toe.normal, below: 1}]
