# Three boxes stacked on a base that tilts slowly (0.05 rad/s, quasi-static), each resting on the
# one below by its two bottom corners (docs/model.md). Tilted by phi, a box (or the boxes above
# an interface, together) slides when tan(phi) reaches that interface's mu, and tips over its
# downhill edge when tan(phi) reaches the half-width over the height of its centre of mass:
#   box3 on box2: tips at atan(0.05 / 0.15) = 0.3218 rad, slides at atan(0.8) = 0.6747 rad
#   box2 (+3) on box1: slides at atan(0.7) = 0.6107 rad, tips at atan(0.2 / 0.1667) = 0.8761 rad
#   the stack on the base: slides at atan(0.9) = 0.7328 rad, tips at atan(0.3 / 0.2429) = 0.8901 rad
# So the tall top box tips first: its uphill corner (b3r) lifts at 6.435 s, and it topples off.
# With a wide top box (--set of tests/bodies/stack_test.cpp) box 2 slides first, carrying box 3;
# with mu = 0.5 under the base's corners, the whole stack slides first.
name: stack
description: "Subsystems: three boxes stacked on a tilting base; the tall top box tips off first"
base:
  tilt: {mode: prescribed, profile: {type: constant_rate, rate: 0.05}}
subsystems:
  # each box's frame at its centre of mass; I = m (w^2 + h^2) / 12
  - name: box1
    bodies: [{name: box1, mass: 4, inertia: 4 * (0.6^2 + 0.2^2) / 12}]
    joints: [{type: floating, child: box1, coordinates: [x1, y1, th1]}]
    points:
      - {name: b1l, body: box1, at: [-0.3, -0.1]}
      - {name: b1r, body: box1, at: [0.3, -0.1]}
  - name: box2
    bodies: [{name: box2, mass: 2, inertia: 2 * (0.4^2 + 0.2^2) / 12}]
    joints: [{type: floating, child: box2, coordinates: [x2, y2, th2]}]
    points:
      - {name: b2l, body: box2, at: [-0.2, -0.1]}
      - {name: b2r, body: box2, at: [0.2, -0.1]}
  - name: box3
    bodies: [{name: box3, mass: 1, inertia: (0.1^2 + 0.3^2) / 12}]
    joints: [{type: floating, child: box3, coordinates: [x3, y3, th3]}]
    points:
      - {name: b3l, body: box3, at: [-0.05, -0.15]}
      - {name: b3r, body: box3, at: [0.05, -0.15]}
contacts:
  # box1's corners on the base, box2's on box1's top face, box3's on box2's
  - {name: b1l, at: [-0.3, 0], friction_static: 0.9}
  - {name: b1r, at: [0.3, 0], friction_static: 0.9}
  - {name: b2l, surface: box1, at: [-0.2, 0.1], extent: [-0.3, 0.3], friction_static: 0.7}
  - {name: b2r, surface: box1, at: [0.2, 0.1], extent: [-0.3, 0.3], friction_static: 0.7}
  - {name: b3l, surface: box2, at: [-0.05, 0.1], extent: [-0.2, 0.2], friction_static: 0.8}
  - {name: b3r, surface: box2, at: [0.05, 0.1], extent: [-0.2, 0.2], friction_static: 0.8}
initial:
  q: {x1: 0, y1: 0.1, x2: 0, y2: 0.3, x3: 0, y3: 0.55}
simulation:
  end_time: 8
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-9
  atol: 1e-11
