# A deck moved by a recorded table (docs/deck.md): one CSV, recorded-motion.csv, holds the time
# and the deck point's heave and roll; each base coordinate reads its own column by the header's
# name (`column:`), through a natural cubic spline. The person is the rigid one of tipping.yaml.
name: recorded-motion
description: "A deck moved by a recorded table: heave and roll from one CSV's columns"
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
  y: {mode: prescribed, profile: {type: table, file: recorded-motion.csv, column: heave}}
  tilt: {mode: prescribed, profile: {type: table, file: recorded-motion.csv, column: roll}}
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
  end_time: 30
  output_interval: 0.1
