# A floor shaking sideways at random (docs/deck.md): band-limited noise, flat from 0.5 to 2 Hz,
# of 0.3 m/s^2 rms acceleration, seeded, under the person of tipping.yaml. The supports' shear
# is what accelerates the person's centre of mass (test tests/model/band_noise_test.cpp), and
# Graham's criterion counts the moments the shaking would tip a rigid stance.
name: shaking-floor
description: "A person on a floor shaking sideways at random (0.5-2 Hz, 0.3 m/s^2 rms)"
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
    profile: {type: random, band: [0.5, 2], rms: 0.3, quantity: acceleration, components: 150,
              seed: 3}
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
  output_interval: 0.01
