# Pumping the board in the sagittal plane (docs/skateboard.md): the board of kick-turn.yaml (a
# deck on two wheel bodies rolling on the ground, rolling resistance 0.005) with the rider
# standing on its middle. The rider sways fore and aft at the ankle (prescribed: 0.02 (1 -
# cos(pi t)) rad, 0.5 Hz from rest), and the feet's shear drives the board the other way. Nothing
# outside pushes along the ground but the wheels: with no rolling resistance, the centre of mass
# of everything stays put but for the wheels' spin inertia, M dx_com + 2 (I_w / R^2) dx_board = 0
# (test tests/bodies/kick_turn_test.cpp); with it, the board moves only while the feet's shear
# overcomes c_rr N at the wheels.
name: pump
description: "Skateboard, sagittal: the rider sways at the ankle and the feet's shear drives the board"
world: {gravity: 9.81}
subsystems:
  - name: board
    bodies:
      - {name: deck, mass: 2, inertia: 2 * 0.8^2 / 12, com: [0, -0.02]}
      - {name: rear_wheel, mass: 0.2, inertia: 0.2 * 0.03^2 / 2}
      - {name: front_wheel, mass: 0.2, inertia: 0.2 * 0.03^2 / 2}
    joints:
      - {type: floating, child: deck, coordinates: [xd, yd, thd]}
      - {type: revolute, parent: deck, child: rear_wheel, parent_point: [-0.225, -0.07],
         coordinate: spin_rear, reference: relative}
      - {type: revolute, parent: deck, child: front_wheel, parent_point: [0.225, -0.07],
         coordinate: spin_front, reference: relative}
    points:
      - {name: rear_axle, body: rear_wheel, at: [0, 0]}
      - {name: front_axle, body: front_wheel, at: [0, 0]}
  - name: rider
    bodies:
      - {name: foot, mass: 1, inertia: 0.005, com: [0.05, 0.03]}
      - {name: body, mass: 74, inertia: 66 - 74 * 0.83^2, com: [0, 0.83]}
    joints:
      - {type: floating, child: foot, coordinates: [xf, yf, thf]}
      - {type: revolute, parent: foot, child: body, parent_point: [0, 0.08], coordinate: ankle,
         reference: relative,
         drive: {ankle: {mode: prescribed,
                         profile: {type: sine, amplitude: -0.02, frequency: 0.5,
                                   phase: pi / 2, offset: 0.02}}}}
    points:
      - {name: heel, body: foot, at: [-0.06, 0]}
      - {name: toe, body: foot, at: [0.20, 0]}
contacts:
  - {name: rear, point: rear_axle, at: [-0.225, 0], wheel: {radius: 0.03, rolling_resistance: 0.005}}
  - {name: front, point: front_axle, at: [0.225, 0], wheel: {radius: 0.03, rolling_resistance: 0.005}}
  - {name: heel, surface: deck, at: [-0.13, 0], extent: [-0.27, 0.53], friction_static: 1}
  - {name: toe, surface: deck, at: [0.13, 0], extent: [-0.53, 0.27], friction_static: 1}
initial:
  # the deck's top 0.1 m above the ground; the ankle 0.07 m behind the board's centre
  q: {xd: 0, yd: 0.1, xf: -0.07, yf: 0.1}
simulation:
  end_time: 10
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
  energy_accounting: true
