# Separation: a puck (its centre of mass at its contact point, so it cannot tip) on a platform
# that translates with a growing acceleration a = k t, k = 0.5 m/s^3. It slips when the friction
# needed, a / g, reaches mu_s: at a = mu_s g = 3 m/s^2, t = 6 s; then kinetic friction
# mu_k g = 2 m/s^2 drags it, and its slip speed relative to the platform is
# v(t) = mu_k g (t - 6) - k (t^2 - 36) / 2.
name: slip
description: "Separation: a puck on a platform accelerating ever harder slips at a = mu_s g"
model:
  name: puck
  gravity: 10
  bodies:
    - {name: puck, mass: 2, inertia: 0.01}
  joints:
    - {type: floating, child: puck, coordinates: [x, y, th]}
  points:
    - {name: bottom, body: puck, at: [0, 0]}
base:
  x:
    mode: prescribed
    profile: {type: polynomial, coefficients: [0, 0, 0, 0.5/6]}   # x_b = k t^3 / 6
contacts:
  - {name: bottom, point: bottom, at: [0, 0], friction_static: 0.3, friction_kinetic: 0.2}
initial:
  q: {x: 0, y: 0, th: 0}
simulation:
  end_time: 8
  output_interval: 0.01
  integrator: cvode-adams
  rtol: 1e-10
  atol: 1e-12
