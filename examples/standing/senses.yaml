# Balance through the senses: the standing pendulum of delayed-pendulum.yaml (75 kg, h = 0.83 m,
# J = 66 kg m^2) on a platform that tilts 0.035 rad (2 degrees) toes-up over one second. The ankle
# torque is a PD law on a weighted sum of what three channels report about the body's tilt, each
# 0.15 s late (Peterka's sensory integration; docs/senses.md):
#   vestibular: the angle in the world; proprioceptive: the angle to the platform; visual: the
#   angle to the room, which stays still.
# The proprioceptive share makes the body lean with the platform. It settles at the world angle
# phi with m g h sin(phi) = KP (phi - 0.7 beta) + k (phi - beta): phi = 0.06408 rad for
# beta = 0.035 rad, th = phi - beta = 0.02908 rad on the platform (k: the passive stiffness).
# Try a deficit: --set controller.deficit=vestibular-loss (or eyes-closed, neuropathy,
# slowed-reflexes).
name: senses
description: "Standing on a tilting platform under sensory feedback: vestibular, proprioceptive, visual"
model:
  gravity: 9.81
  bodies: [{name: body, mass: 75, inertia: 66 - 75 * 0.83^2, com: [0, 0.83]}]
  joints: [{type: revolute, parent: platform, child: body, coordinate: th}]
  actuators: [{name: ankle, body: body, reaction: platform}]
base:
  tilt:
    mode: prescribed
    profile: {type: smooth_ramp, from: 0, to: 0.035, start: 1, duration: 1}
controller:
  type: sensory
  actuator: ankle
  kp: 943.9
  kd: 313.5
  channels:
    vestibular: {weight: 0.1, delay: 0.15, noise: {psd: 1e-7, corner: 1, seed: 7}}
    proprioceptive: {weight: 0.7, delay: 0.15}
    visual: {weight: 0.2, delay: 0.15}
  passive: {coordinate: th, stiffness: 60, damping: 20}
initial:
  q: {th: 0}
simulation:
  end_time: 30
  output_interval: 0.01
