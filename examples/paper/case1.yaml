# Paper case 1 (docs/paper-biped.md): double support on a platform spinning at
# betad = 1 rad/s; hip PD u12 = -(400 th1 + 40 th1d), u13 = +(400 th1 + 40 th1d), u23 = 0.
name: paper-case1
description: "Paper case 1: double support, platform spinning at betad = 1 rad/s"
model:
  builtin: paper-biped          # r = 3, l = 1, k1 = 0.28, k = 0.46, I = 3.25/1.4/1.4, m = 50/12/12, g = 10
base:
  spin:
    mode: prescribed
    profile: {type: constant_rate, rate: 1.0}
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
  # not stiff: Boost.Odeint's Dormand-Prince 5(4) takes 223-349 steps over kp = 300-1500, and
  # every angle of every sample is within 3e-11 rad of a tight reference (docs/simulation.md)
  integrator: odeint-dopri5
  rtol: 1e-8
  atol: 1e-10
