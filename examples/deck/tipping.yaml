# Graham's tipping criterion on a slowly tilting deck (docs/deck.md): the person of
# sea-heave.yaml (a rigid 74 kg body on a 0.26 m foot, its centre of mass 0.9 m up, held upright
# by a stiff ankle PD) stands on a deck that tilts at 0.01 rad/s, quasi-statically. The
# supports' resultant passes through the centre of mass, so it meets the deck at
# com_along - h tan(tilt): when that reaches the heel, 0.06 m behind, the toe unloads. The
# criterion says so beforehand, tan(tilt) = (com_along + 0.06) / h, about 0.068 rad: the
# summary's motion-induced interruption is the toe's lift-off.
name: tipping
description: "A person on a slowly tilting deck: Graham's tipping criterion against the toe's lift-off"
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
  tilt: {mode: prescribed, profile: {type: constant_rate, rate: 0.01}}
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
  stop_when: [{column: thf, below: -0.2}]
