# Balance strategies (docs/human.md): a mixed strategy. The ankle is passive as in
# strategy-hip.yaml, the knee stiff, and both the ankle and the hip torques are a state feedback
# designed by `sepdyn analyze --design lqr --actuators ankle_torque,hip_torque` (Q = I,
# R = 1e-4 I). The optimal mix leans on the ankle for this 2 cm translation (about 0.8 of the
# torques' changes) but holds the centre of mass four times closer than the ankle strategy does.
description: "Mixed strategy: ankle and hip torques (LQR) balance a 2 cm platform translation"
name: strategy-mixed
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
      - actuator: ankle_torque
        coordinate: ankle
        kp: 1385.7685946697452
        kd: 439.22959261324831
      - actuator: ankle_torque
        coordinate: knee
        kp: 558.82634583749541
        kd: 247.96052261853774
      - actuator: ankle_torque
        coordinate: hip
        kp: 303.79008489989536
        kd: 103.79786161941907
      - actuator: hip_torque
        coordinate: ankle
        kp: 363.34831300600001
        kd: 124.82596762087184
      - actuator: hip_torque
        coordinate: knee
        kp: 638.92535272488612
        kd: 119.66823411536431
      - actuator: hip_torque
        coordinate: hip
        kp: 360.68948301809735
        kd: 139.27299010439322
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
