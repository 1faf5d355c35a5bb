# Paper case 2 (docs/paper-biped.md): as case 1 with the platform's spin rate
# betad = sin(pi t) (beta(0) = 0); hip PD u12 = -(400 th1 + 40 th1d), u13 = +(...), u23 = 0.
name: paper-case2
description: "Paper case 2: double support, betad = sin(pi t)"
model:
  builtin: paper-biped          # r = 3, l = 1, k1 = 0.28, k = 0.46, I = 3.25/1.4/1.4, m = 50/12/12, g = 10
base:
  spin:
    mode: prescribed
    profile: {type: sine, of: rate, amplitude: 1, angular_frequency: pi}   # betad = sin(pi t)
contacts:
  - {name: foot2, point: foot2, at: [sin(pi/4), 0]}
  - {name: foot3, point: foot3, at: [-sin(pi/4), 0]}
controller:
  type: hip-pd
  kp: 400
  kd: 40
initial:
  # torso centre of mass above the hip at (0, cos(pi/4)), all at rest
  q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation:
  end_time: 10
  # the paper's reading: a foot's friction cone holds its in-plane shear; the out-of-plane
  # (Euler, Coriolis) loads are recorded as <foot>.lateral (docs/paper-cases.md)
  friction_check: in-plane
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-9
  atol: 1e-11
