# Paper case 3 (docs/paper-biped.md): single support on the right (outer) foot,
# left leg free, betad = 1 rad/s. The paper's co-activation law U = -K E'(Theta - Theta*) - L E'
# Thetad cannot stabilise this stance on its own (docs/paper-cases.md); the reference adds a
# stance-ankle PD referenced to the gravito-inertial vertical at the centre of mass.
name: paper-case3
description: "Paper case 3: single support on the right foot, betad = 1 rad/s, co-activation + ankle PD"
model:
  builtin: paper-biped
  parameters: {ankle_actuators: true}
base:
  spin:
    mode: prescribed
    profile: {type: constant_rate, rate: 1.0}
contacts:
  - {name: foot2, point: foot2, at: [0, 0]}
controller:
  - type: coactivation
    actuators: [u12, u13, u23]
    coordinates: [th1, th2, th3]
    K: [300, 300, 200]
    L: [50, 50, 50]
    reference: {th1: 0, th2: pi, th3: pi}
  - type: ankle-pd
    actuator: ankle2
    coordinate: th2
    kp: 1500
    kd: 300
    upright: pi
    reference: gravito-inertial
initial:
  # standing straight on the right foot at the platform origin: hip at (0, 1)
  q: {x: 0, y: 1.28, th1: 0, th2: pi, th3: pi}
simulation:
  end_time: 10
  # the paper's reading: a foot's friction cone holds its in-plane shear; the out-of-plane
  # (Euler, Coriolis) loads are recorded as <foot>.lateral (docs/paper-cases.md)
  friction_check: in-plane
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-9
  atol: 1e-11
