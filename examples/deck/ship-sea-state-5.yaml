# A crew member standing on a ship's deck in sea state 5 (docs/deck.md): significant height
# 3.3 m and modal period 9.7 s (the NATO sea-state table's means), Pierson-Moskowitz (gamma 1, as
# DNV-RP-C205 gives for Tp / sqrt(Hs) = 5.3). The deck point heaves and rolls through its response
# amplitude operators, per metre of wave amplitude against the wave's frequency: illustrative
# tables for a mid-size vessel in beam seas (heave following the wave at low frequency and
# filtering it out above 1 rad/s; roll resonant at 0.55 rad/s, 11.4 s). One sea, one seed: both
# responses move with the same waves. The person is the rigid one of tipping.yaml; the summary
# gives the motion sickness dose and Graham's motion-induced interruptions.
name: ship-sea-state-5
description: "A crew member on a ship's deck in sea state 5: heave and roll through the deck point's RAOs"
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
    profile:
      type: rao
      sea: &sea {hs: 3.3, tp: 9.7, gamma: 1, components: 200, seed: 5}
      rao:  # heave, m per m of wave amplitude
        frequency: [0.2, 0.4, 0.6, 0.8, 1.0, 1.2, 1.5]
        gain: [1.0, 0.98, 0.9, 0.6, 0.3, 0.1, 0.02]
        phase: [0, -0.1, -0.3, -0.8, -1.4, -2.0, -2.5]
  tilt:
    mode: prescribed
    profile:
      type: rao
      sea: *sea
      rao:  # roll, rad per m of wave amplitude
        frequency: [0.2, 0.4, 0.5, 0.55, 0.6, 0.8, 1.2]
        gain: [0.005, 0.02, 0.06, 0.09, 0.06, 0.015, 0.003]
        phase: [-1.571, -1.7, -2.2, -2.8, -3.4, -4.3, -4.6]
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
  end_time: 120
  output_interval: 0.05
