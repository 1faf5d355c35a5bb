# A kick-turn's first half in the sagittal plane (docs/skateboard.md): a 2 kg board on two wheels
# (each its own body on a revolute axle: R = 0.03 m, rolling on the ground with rolling
# resistance 0.01), the rider of tipping.yaml standing on its tail (heel 0.26 m behind the board's
# centre, behind the rear axle at -0.225 m). The rider leans back slowly, the ankle prescribed
# from 0 to 0.1 rad over 8 s, carrying the whole centre of mass (rider and board) back. When it
# passes over the rear wheel's contact with the ground, the front wheel's support vanishes: a
# real lift-off of the board from the ground, where the statics put it.
name: kick-turn
description: "Skateboard, sagittal: the rider leans back on the tail until the front wheel lifts off"
world: {gravity: 9.81}
subsystems:
  - name: board
    # the board's frame at the middle of its deck's top face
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
                         profile: {type: smooth_ramp, from: 0, to: 0.1, start: 0, duration: 8}}}}
    points:
      - {name: heel, body: foot, at: [-0.06, 0]}
      - {name: toe, body: foot, at: [0.20, 0]}
contacts:
  # the wheels on the ground; the rider's foot on the deck's tail
  - {name: rear, point: rear_axle, at: [-0.225, 0], wheel: {radius: 0.03, rolling_resistance: 0.01}}
  - {name: front, point: front_axle, at: [0.225, 0], wheel: {radius: 0.03, rolling_resistance: 0.01}}
  - {name: heel, surface: deck, at: [-0.26, 0], extent: [-0.14, 0.66], friction_static: 1}
  - {name: toe, surface: deck, at: [0.0, 0], extent: [-0.4, 0.4], friction_static: 1}
initial:
  # the deck's top 0.1 m above the ground; the ankle 0.2 m behind the board's centre
  q: {xd: 0, yd: 0.1, xf: -0.2, yf: 0.1}
simulation:
  end_time: 8
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
  energy_accounting: true
  stop_when: [{column: thd, above: 0.3}]
