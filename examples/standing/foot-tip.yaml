# A person on feet of finite length, on a platform tilting toes-down very slowly (0.01 rad/s).
# The foot's sole touches the platform at the heel (0.06 m behind the ankle) and the toe (0.20 m
# ahead); a stiff ankle PD holds the body square to the foot, so the person tilts as one rigid
# body. Quasi-statically the centre of pressure is where the line of gravity through the centre of
# mass meets the sole, cop = x_c + y_c tan(alpha) in the platform frame, with the centre of mass
# at x_c = 0.000667 m, y_c = 0.967333 m. It reaches the toe, and the heel lifts, at
# tan(alpha) = (0.20 - x_c) / y_c: alpha = 0.20327 rad, t = 20.327 s (docs/senses.md).
name: foot-tip
description: "A rigid stance on finite feet tips onto its toes when the tilt reaches 0.2033 rad"
model:
  gravity: 9.81
  bodies:
    # the foot's frame on its sole below the ankle; the body's at the ankle
    - {name: foot, mass: 1, inertia: 0.005, com: [0.05, 0.03]}
    - {name: body, mass: 74, inertia: 74 * 0.3^2, com: [0, 0.9]}
  joints:
    - {type: floating, child: foot, coordinates: [xf, yf, thf]}
    - {type: revolute, parent: foot, child: body, parent_point: [0, 0.08], coordinate: ankle,
       reference: relative}
  points:
    - {name: heel, body: foot, at: [-0.06, 0]}
    - {name: toe, body: foot, at: [0.20, 0]}
  actuators: [{name: ankle_torque, body: body, reaction: foot}]
base:
  tilt:
    mode: prescribed
    profile: {type: constant_rate, rate: -0.01}   # toes down
contacts:
  - {name: heel, point: heel, at: [-0.06, 0], friction_static: 1}
  - {name: toe, point: toe, at: [0.20, 0], friction_static: 1}
controller:
  type: linear
  gains: [{actuator: ankle_torque, coordinate: ankle, kp: 1e6, kd: 2e4}]
  reference: {ankle: 0}
initial:
  q: {xf: 0, yf: 0, thf: 0, ankle: 0}
simulation:
  end_time: 21
  output_interval: 0.01
  stop_when: [{column: com_y, below: 0.5}]
