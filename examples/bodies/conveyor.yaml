# A driven subsystem: a 1 kg block (0.2 m square, mu = 0.3) on a 4 kg cart whose rail coordinate
# xc is prescribed, xc = 2 t^2 (4 m/s^2, more than mu g = 2.94 m/s^2). The block cannot keep up:
# it slips at the start, friction mu m g pushes it forward at mu g, it falls back along the cart
# by (a - mu g) t^2 / 2, and the cart's drive supplies M a + mu m g = 18.943 N (column xc.drive).
# At a = 1 m/s^2 (--set 'subsystems[0].joints[0].drive.xc.profile.coefficients=[0, 0, 0.5]') it
# rides along, held by a shear m a, and the drive supplies (M + m) a (docs/model.md).
name: conveyor
description: "Driven subsystem: a cart prescribed at 4 m/s^2 loses its block, which slides at mu g"
subsystems:
  - name: cart
    bodies: [{name: cart, mass: 4, inertia: 1.4}]
    joints:
      - type: floating
        child: cart
        coordinates: {x: xc}
        at: [0, 0]
        drive: {xc: {mode: prescribed, profile: {type: polynomial, coefficients: [0, 0, 2]}}}
  - name: block
    bodies: [{name: block, mass: 1, inertia: (0.2^2 + 0.2^2) / 12}]
    joints: [{type: floating, child: block, coordinates: [xk, yk, thk]}]
    points:
      - {name: rear, body: block, at: [-0.1, -0.1]}
      - {name: front, body: block, at: [0.1, -0.1]}
contacts:
  - {name: rear, surface: cart, at: [-0.1, 0], extent: [-0.9, 1.1], friction_static: 0.3}
  - {name: front, surface: cart, at: [0.1, 0], extent: [-1.1, 0.9], friction_static: 0.3}
initial:
  q: {xk: 0, yk: 0.1}
simulation:
  end_time: 1
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
