# A deck heaving with an irregular sea (docs/deck.md): the deck follows the surface of a
# Pierson-Moskowitz sea (JONSWAP with gamma = 1, as DNV-RP-C205 gives for Tp / sqrt(Hs) >= 5) of
# significant height Hs = 1 m and peak period Tp = 8 s, synthesised from 200
# seeded random-phase harmonics. A 75 kg person stands on it, as one rigid body on a finite foot
# held upright by a stiff ankle PD. A heave tilts nothing, so the person rides it without
# swaying, and the deck carries the weight and the heave's inertial load, M (g + yb''), on the
# heel and the toe: between 663 N and 836 N over this minute.
name: sea-heave
description: "A person standing on a deck that heaves with an irregular sea (Hs 1 m, Tp 8 s)"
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
  y:
    mode: prescribed
    profile: {type: sea, hs: 1, tp: 8, gamma: 1, components: 200, seed: 7}
contacts:
  - {name: heel, point: heel, at: [-0.06, 0], friction_static: 1}
  - {name: toe, point: toe, at: [0.20, 0], friction_static: 1}
controller:
  type: linear
  gains: [{actuator: ankle_torque, coordinate: ankle, kp: 1500, kd: 300}]
  reference: {ankle: 0}
initial:
  q: {xf: 0, yf: 0, thf: 0, ankle: 0}
simulation:
  end_time: 60
  output_interval: 0.05
