# A single inverted pendulum on a fixed base under ankle PD control: 75 kg, centre of mass
# h = 0.83 m above the ankle, J = 66 kg m^2 about the ankle, g = 9.81. The linearisation is
# J thdd + kd thd + (kp - m g h) th = 0, so the upright stance diverges for kp < m g h =
# 610.6725 N m/rad and, with kp above it, flutters when kd turns negative, at
# w = sqrt((kp - m g h) / J) (docs/analysis.md, "Stability along a parameter").
name: inverted-pendulum
description: "An inverted pendulum under ankle PD: stable iff kp > m g h and kd > 0"
model:
  gravity: 9.81
  bodies: [{name: body, mass: 75, inertia: 66 - 75 * 0.83^2, com: [0, 0.83]}]
  joints: [{type: revolute, parent: platform, child: body, coordinate: th}]
  actuators: [{name: ankle, body: body, reaction: platform}]
controller:
  type: linear
  gains: [{actuator: ankle, coordinate: th, kp: 943.9, kd: 313.5}]
  reference: {th: 0}
initial:
  q: {th: 0}   # the upright stance: the first equilibrium search starts here
simulation:
  end_time: 5
  output_interval: 0.01
