# The paper biped carrying a box against its torso on the spinning platform (docs/model.md). The
# box (4 kg, 0.2 m deep, 0.4 m tall) rests its far bottom corner in the hands, a short surface on
# the torso 0.2 m out from the chest, and leans its top inner corner on the chest: held by the
# chest and the hands, a contact pair on one body of another subsystem. About the hands, the
# box's weight (lever 0.1 m) presses its top on the chest (lever 0.4 m): N = m g / 4 at rest. The
# spin's centrifugal load F = m betad^2 (r + x) pulls the box outward (lever 0.2 m): N = m g / 4
# - F / 2, so the chest lets go when F = m g / 2, at betad = sqrt(g / (2 (r + x))) = 1.246 rad/s
# for the box's centre 0.22 m outside the torso (x) and r = 3: the chest contact lifts off when
# its support force vanishes, and the box tips out about the hands and falls.
name: carry
description: "Subsystems: the paper biped carries a box against its torso; the spin-up releases it"
subsystems:
  - {name: biped, builtin: paper-biped}
  - name: box
    # the box's frame at its centre of mass; I = m (w^2 + h^2) / 12
    bodies: [{name: box, mass: 4, inertia: 4 * (0.2^2 + 0.4^2) / 12}]
    joints: [{type: floating, child: box, coordinates: [xbox, ybox, abox]}]
    points:
      - {name: far_corner, body: box, at: [0.1, -0.2]}
      - {name: top_inner, body: box, at: [-0.1, 0.2]}
base:
  spin:
    mode: prescribed
    # slowly (quasi-static): the rate from 0 to 1.5 rad/s over 15 s
    profile: {type: smooth_ramp, of: rate, from: 0, to: 1.5, start: 0, duration: 15}
contacts:
  - {name: biped/foot2, point: biped/foot2, at: [sin(pi/4), 0]}
  - {name: biped/foot3, point: biped/foot3, at: [-sin(pi/4), 0]}
  # in the torso's frame (origin at its centre of mass, y along it): the hands 0.32 m out and
  # 0.2 m below the centre, facing up; the chest 0.12 m out, facing out, along the whole torso
  - {name: hands, point: far_corner, surface: biped/torso, at: [0.32, -0.2], normal: [0, 1],
     extent: [-0.03, 0.03], friction_static: 1.2}
  - {name: chest, point: top_inner, surface: biped/torso, at: [0.12, 0.2], normal: [1, 0],
     extent: [-0.08, 0.48], friction_static: 0.5}
controller: {type: hip-pd, subsystem: biped, kp: 400, kd: 40}
initial:
  # the biped as in paper case 1; the box's centre 0.1 m in from the hands and 0.2 m above them
  q:
    biped/x: 0
    biped/y: cos(pi/4) + 0.28
    biped/th2: 3*pi/4
    biped/th3: 5*pi/4
    xbox: 0.22
    ybox: cos(pi/4) + 0.28
simulation:
  end_time: 14
  friction_check: in-plane
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-9
  atol: 1e-11
