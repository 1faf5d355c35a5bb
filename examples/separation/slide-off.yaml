# Separation: the slip example's puck on a board of finite length. The board (its surface from
# x = -1 m to x = +1 m about the puck's start) translates with a growing acceleration
# a = k t, k = 0.5 m/s^3; the puck slips at a = mu_s g (t = 6 s) and, dragged by kinetic friction
# mu_k g = 2 m/s^2, lags behind the board by d(u) = -(u^2/2 + u^3/12), u = t - 6. It reaches the
# board's rear end (d = -1 m) at u = 1.2835 s and leaves it: in free fall, it drops
# y = -g (t - t_edge)^2 / 2 past the end without touching down (docs/contact.md).
name: slide-off
description: "Separation: a puck slides off the end of an accelerating board and falls past it"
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
  - {name: bottom, point: bottom, at: [0, 0], extent: [-1, 1], friction_static: 0.3,
     friction_kinetic: 0.2}
initial:
  q: {x: 0, y: 0, th: 0}
simulation:
  end_time: 8
  output_interval: 0.01
  integrator: cvode-adams
  rtol: 1e-10
  atol: 1e-12
