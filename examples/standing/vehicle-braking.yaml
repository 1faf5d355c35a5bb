# A person with eyes closed standing in a braking vehicle (docs/senses.md): the rigid stance on a
# finite foot of deficits.yaml (heel 0.06 m behind the ankle, toe 0.20 m ahead) on a level floor
# that moves forwards at 15 m/s and brakes at 0.3 m/s^2. The ankle torque is Peterka's sensory
# integration with the visual channel lost (eyes closed): W = 0.8 of the loop gain is left. The
# inertial load leans the body forwards, to m_b h (g sin phi + a cos phi) = (KP W + k) phi with
# a = -0.3 m/s^2: phi = -0.0861 rad, the centre of pressure 0.0984 m ahead of the ankle. Try
#   --set controller.deficit=neuropathy    (the heel lifts: a fall forwards)
#   --set controller.deficit=[]            (no deficit: phi = -0.0458 rad)
name: vehicle-braking
description: "A person with eyes closed standing in a vehicle that brakes at 0.3 m/s^2: a rigid stance on a finite foot"
model:
  gravity: 9.81
  bodies:
    # the foot's frame on its sole below the ankle; the body's at the ankle
    - {name: foot, mass: 1, inertia: 0.005, com: [0.05, 0.03]}
    - {name: body, mass: 74, inertia: 66 - 74 * 0.83^2, com: [0, 0.83]}
  joints:
    - {type: floating, child: foot, coordinates: [xf, yf, thf]}
    - {type: revolute, parent: foot, child: body, parent_point: [0, 0.08], coordinate: ankle,
       reference: relative}
  points:
    - {name: heel, body: foot, at: [-0.06, 0]}
    - {name: toe, body: foot, at: [0.20, 0]}
  actuators: [{name: ankle_torque, body: body, reaction: foot}]
base:
  x:
    mode: prescribed
    # the floor moves forwards at 15 m/s and brakes at 0.3 m/s^2 from the start
    profile: {type: polynomial, coefficients: [0, 15, -0.15]}
contacts:
  - {name: heel, point: heel, at: [-0.06, 0], friction_static: 1}
  - {name: toe, point: toe, at: [0.20, 0], friction_static: 1}
controller:
  type: sensory
  actuator: ankle_torque
  body: body
  kp: 943.9
  kd: 313.5
  channels:
    vestibular: {weight: 0.1, delay: 0.15, noise: {psd: 1e-7, corner: 1, seed: 7}}
    proprioceptive: {weight: 0.7, delay: 0.15}
    visual: {weight: 0.2, delay: 0.15}
  passive: {coordinate: ankle, stiffness: 60, damping: 20}
  deficit: eyes-closed
initial:
  q: {xf: 0, yf: 0, thf: 0, ankle: 0}
simulation:
  end_time: 10
  output_interval: 0.01
  stop_when: [{column: thf, above: 0.2, below: -0.2}]   # the foot tips: a fall
