# Separation: the case-1 body, contacts and controller in double support while the platform's
# spin rate ramps slowly (C2 smooth ramp over 30 s) from 0 to 3 rad/s. The inner foot (foot3)
# unloads as the centrifugal force grows and lifts off where the quasi-static force and moment
# balance puts its normal force at zero: betad = 1.6764 rad/s (docs/contact.md). On one foot the
# hip PD cannot hold the body (the single-support stance is a saddle, docs/paper-cases.md): it
# topples outward, its outer foot slides off the platform's edge (a disc of radius 4 m about the
# axis), the legs meet, and the run ends when the centre of mass is 0.5 m below the platform:
# the body has left it. The body's own contacts (hip, head, the legs against each other and
# against the torso) keep every link out of the platform and out of the others.
name: spin-up
description: "Separation: double support while the spin rate ramps to 3 rad/s; the inner foot lifts off, the body is thrown off the edge"
model:
  builtin: paper-biped
  body_contacts: {friction: 2, limb_friction: 0.3}
base:
  # the platform's surface: x in [-7, 1] m of its frame (radius 4 m about the axis at x = -3)
  extent: [-7, 1]
  spin:
    mode: prescribed
    profile: {type: smooth_ramp, of: rate, from: 0, to: 3, start: 0, duration: 30}
contacts:
  # a high-friction surface (mu = 2): the legs' splay needs about 1, and the feet should lift,
  # not slide, for the comparison with the quasi-static prediction
  - {name: foot2, point: foot2, at: [sin(pi/4), 0], friction_static: 2, friction_kinetic: 2}
  - {name: foot3, point: foot3, at: [-sin(pi/4), 0], friction_static: 2, friction_kinetic: 2}
controller: {type: hip-pd, kp: 400, kd: 40}
initial:
  q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation:
  end_time: 30
  # compared with the planar quasi-static prediction: the cones hold the in-plane shear (with
  # the out-of-plane loads, friction_check: total, foot3 would slip out of the plane at 15.80 s)
  friction_check: in-plane
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
  # off the platform's edge the planar model's plane still turns with the platform: stop there
  stop_when: [{column: com_y, below: -0.5}]
