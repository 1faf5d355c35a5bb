# A standing passenger in a bus that brakes to a stop (docs/deck.md): the rigid person of
# tipping.yaml, facing forwards (+x), on a floor whose speed falls smoothly from 15 m/s to rest
# over 11 s (a C2 quintic: the deceleration rises to 1.875 x 15 / 11 = 2.56 m/s^2 at 5.5 s and
# falls back). The inertial load pushes the person forwards, over the toe, 0.20 m ahead of the
# ankle: Graham's criterion foretells the heel's lift-off where a / g reaches
# (0.20 - com_along) / h, about 2.2 m/s^2, and the simulated heel lifts there.
name: bus-braking
description: "A standing passenger in a braking bus: Graham's criterion and the heel's lift-off"
model:
  gravity: 9.81
  bodies:
    - {name: foot, mass: 1, inertia: 0.005, com: [0.05, 0.03]}
    - {name: body, mass: 74, inertia: 66 - 74 * 0.83^2, com: [0, 0.83]}
  joints:
    - {type: floating, child: foot, coordinates: [xf, yf, thf]}
    - {type: revolute, parent: foot, child: body, parent_point: [0, 0.08], coordinate: ankle,
       reference: relative}
  points:
    - {name: heel, body: foot, at: [-0.06, 0]}
    - {name: toe, body: foot, at: [0.20, 0]}
  actuators: [{name: ankle_torque, body: body, reaction: foot}]
base:
  x:
    mode: prescribed
    profile: {type: smooth_ramp, of: rate, from: 15, to: 0, start: 0, duration: 11}
contacts:
  - {name: heel, point: heel, at: [-0.06, 0], friction_static: 1}
  - {name: toe, point: toe, at: [0.20, 0], friction_static: 1}
controller:
  type: linear
  gains: [{actuator: ankle_torque, coordinate: ankle, kp: 20000, kd: 2000}]
  reference: {ankle: 0}
initial:
  q: {xf: 0, yf: 0, thf: 0, ankle: 0}
simulation:
  end_time: 8
  output_interval: 0.01
  stop_when: [{column: thf, below: -0.3}]
