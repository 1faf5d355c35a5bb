# Two subsystems coupled only by friction: a 1 kg block (0.2 m square) slides at 2 m/s on a
# 4 kg cart at rest; the cart runs on a frictionless floor (a rail: its one coordinate is xc),
# mu = 0.3 between them. Friction mu m g slows the block at mu g and drives the cart at
# mu g m / M, so the slip dies at t = v0 / (mu g (1 + m / M)) = 0.54366 s, after 0.54366 m of
# sliding, and the two move on together at m v0 / (m + M) = 0.4 m/s (docs/model.md).
name: block-on-cart
description: "Subsystems: a block sliding on a cart on a frictionless floor sticks at 0.5437 s"
subsystems:
  - name: cart
    # the cart's frame is on its top face; it rides the floor's rail (y and angle fixed)
    bodies: [{name: cart, mass: 4, inertia: 1.4}]
    joints: [{type: floating, child: cart, coordinates: {x: xc}, at: [0, 0]}]
  - name: block
    # 0.2 m square: I = m (a^2 + b^2) / 12; its frame at its centre of mass
    bodies: [{name: block, mass: 1, inertia: (0.2^2 + 0.2^2) / 12}]
    joints: [{type: floating, child: block, coordinates: [xk, yk, thk]}]
    points:
      - {name: rear, body: block, at: [-0.1, -0.1]}
      - {name: front, body: block, at: [0.1, -0.1]}
contacts:
  # the block's bottom corners on the cart's top face (2 m long), sliding at the start
  - {name: rear, surface: cart, at: [-0.1, 0], extent: [-0.9, 1.1], mode: sliding,
     friction_static: 0.3}
  - {name: front, surface: cart, at: [0.1, 0], extent: [-1.1, 0.9], mode: sliding,
     friction_static: 0.3}
initial:
  q: {xk: 0, yk: 0.1}
  qd: {xk: 2}
simulation:
  end_time: 1.5
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
