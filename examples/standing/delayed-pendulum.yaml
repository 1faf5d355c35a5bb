# A person standing still, as a single inverted pendulum on a fixed base: 75 kg, centre of mass
# h = 0.83 m above the ankle, J = 66 kg m^2 about the ankle, g = 9.81. The ankle torque is a PD
# on the sway angle the nervous system sensed tau seconds ago:
#   J thdd = m g h th - KP th(t - tau) - KD thd(t - tau)
# With KP = 943.9 N m/rad and KD = 313.5 N m s/rad the stance is stable up to the delay margin
# tau* = 0.2422 s (crossing at 3.622 rad/s; docs/senses.md derives both), and no PD gains at all
# stabilise it beyond sqrt(2 J / (m g h)) = 0.4649 s. Here tau = 0.2 s: the sway settles.
name: delayed-pendulum
description: "Upright stance under ankle PD with a 0.2 s sensory delay"
model:
  gravity: 9.81
  bodies: [{name: body, mass: 75, inertia: 66 - 75 * 0.83^2, com: [0, 0.83]}]
  joints: [{type: revolute, parent: platform, child: body, coordinate: th}]
  actuators: [{name: ankle, body: body, reaction: platform}]
controller:
  type: linear
  delay: 0.2
  gains: [{actuator: ankle, coordinate: th, kp: 943.9, kd: 313.5}]
  reference: {th: 0}
initial:
  q: {th: 0.02}   # leaning 1.1 degrees forward, held there before the start
simulation:
  end_time: 20
  output_interval: 0.01
