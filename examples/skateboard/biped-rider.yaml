# The paper's biped riding the sagittal board of pump.yaml (docs/skateboard.md): the board is a
# deck on two wheel bodies rolling on the ground; the biped (legs shortened to 0.9 m, feet
# 0.46 m apart on the deck) stands on it through its two point feet with friction, and its hip
# PD (400 N m/rad, 40 N m s/rad) brings its torso back from a 0.05 rad lean. The torso's swing
# reaches the board only through the feet's shear, which drives the board along. Without
# rolling resistance nothing outside pushes along the ground but the wheels' spin inertia, so
# M dx_com + 2 (I_w / R^2) dx_board = 0 from rest (tests/bodies/sagittal_board_test.cpp).
name: biped-rider
description: "Skateboard, sagittal: the paper biped rights its torso on a board that rolls free"
subsystems:
  - name: board
    bodies:
      - {name: deck, mass: 2, inertia: 2 * 0.8^2 / 12, com: [0, -0.02]}
      - {name: rear_wheel, mass: 0.2, inertia: 0.2 * 0.03^2 / 2}
      - {name: front_wheel, mass: 0.2, inertia: 0.2 * 0.03^2 / 2}
    joints:
      - {type: floating, child: deck, coordinates: [xd, yd, thd]}
      - {type: revolute, parent: deck, child: rear_wheel, parent_point: [-0.225, -0.07],
         coordinate: spin_rear, reference: relative}
      - {type: revolute, parent: deck, child: front_wheel, parent_point: [0.225, -0.07],
         coordinate: spin_front, reference: relative}
    points:
      - {name: rear_axle, body: rear_wheel, at: [0, 0]}
      - {name: front_axle, body: front_wheel, at: [0, 0]}
  - name: rider
    builtin: paper-biped
    parameters: {l2: 0.9, l3: 0.9, g: 9.81}
contacts:
  - {name: rear, point: rear_axle, at: [-0.225, 0], wheel: {radius: 0.03}}
  - {name: front, point: front_axle, at: [0.225, 0], wheel: {radius: 0.03}}
  # the feet 0.9 sin(0.26) = 0.2313 m either side of the hip, on the deck's top
  - {name: rider/foot2, point: rider/foot2, surface: deck, at: [0.9 * sin(0.26), 0],
     extent: [-0.63, 0.17], friction_static: 1}
  - {name: rider/foot3, point: rider/foot3, surface: deck, at: [-0.9 * sin(0.26), 0],
     extent: [-0.17, 0.63], friction_static: 1}
controller: {type: hip-pd, subsystem: rider, kp: 400, kd: 40}
initial:
  # the deck's top 0.1 m above the ground; the hip over the board's centre; the torso leaning
  # 0.05 rad forward (its centre of mass 0.28 m from the hip)
  q: {xd: 0, yd: 0.1, rider/x: 0.28 * sin(0.05), rider/y: 0.1 + 0.9 * cos(0.26) + 0.28 * cos(0.05),
      rider/th1: 0.05, rider/th2: pi - 0.26, rider/th3: pi + 0.26}
simulation:
  end_time: 5
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
  energy_accounting: true
