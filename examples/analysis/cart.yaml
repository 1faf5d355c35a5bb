# Analysis: paper case 1's stance on a sprung cart that rides the spinning platform radially
# (base x dynamic: 20 kg, 5000 N/m, 400 N s/m, at rest at x_b = 0). The body's centrifugal load
# pushes the cart outward until the spring holds it (0.04525 m, 226.3 N, passed on by the feet
# as shear). `sepdyn analyze` finds that equilibrium and maps which platform-speed kicks the
# stance survives: --basin-x q.th1=-0.3:0.3:11 --basin-y qd.xb=-1:1:11 (docs/analysis.md).
name: cart
description: "Case 1 on a sprung radial cart of the spinning platform: a platform-speed kick for the basin map"
model:
  builtin: paper-biped
base:
  spin:
    mode: prescribed
    profile: {type: constant_rate, rate: 1.0}
  x:
    mode: dynamic
    inertia: 20
    damping: 400
    stiffness: 5000
    profile: {type: constant, value: 0}
contacts:
  - {name: foot2, point: foot2, at: [sin(pi/4), 0]}
  - {name: foot3, point: foot3, at: [-sin(pi/4), 0]}
controller:
  type: hip-pd
  kp: 400
  kd: 40
initial:
  q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation:
  end_time: 10
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-9
  atol: 1e-11
