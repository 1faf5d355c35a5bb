# A rolling contact: a 2 kg disc of radius 0.3 m (I = m R^2 / 2) released on a platform tilted
# by 0.2 rad. Rolling without slipping it accelerates down the slope at g sin(a) / (1 + I / (m
# R^2)) = 2/3 g sin(a), and its friction needs only tan(a) / 3 = 0.068 of the normal force; with
# mu = 0.05 it skids instead, at g (sin a - mu cos a), spun up by mu m g cos(a) R / I
# (docs/contact.md, "Wheels").
name: wheel
description: "Subsystems: a disc rolls down a tilted platform without slipping (or skids, at low mu)"
subsystems:
  - name: wheel
    bodies: [{name: disc, mass: 2, inertia: 2 * 0.3^2 / 2}]
    joints: [{type: floating, child: disc, coordinates: [xw, yw, thw]}]
    points: [{name: centre, body: disc, at: [0, 0]}]
world: {gravity: 9.81}
base:
  tilt: {mode: prescribed, profile: {type: constant, value: 0.2}}
contacts:
  - {name: rim, point: centre, at: [0, 0], wheel: {radius: 0.3}, friction_static: 0.5}
initial:
  q: {xw: 0, yw: 0.3}
simulation:
  end_time: 2
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
