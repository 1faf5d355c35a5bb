# The sensory deficits compared on one base motion (docs/senses.md): a 75 kg person standing as
# one rigid body on a foot of finite length (heel 0.06 m behind the ankle, toe 0.20 m ahead), on
# a platform that tilts 0.02 rad toes-up over one second. The ankle torque is Peterka's sensory
# integration: a PD law on the weighted sum of the vestibular (0.1), proprioceptive (0.7) and
# visual (0.2) tilt, each 0.15 s late, and a passive ankle stiffness and damping.
# The proprioceptive share makes the body lean back with the platform. Statically, to first
# order, the world lean is phi = (KP w_p + k) beta / (KP W + k - m g h), W the sum of the weights:
# a deficit that lowers W softens the stance, and the heel takes the whole load once the centre
# of pressure reaches it. Run it as it is and with each deficit, then overlay the runs:
#   --set controller.deficit=vestibular-loss | eyes-closed | neuropathy | slowed-reflexes
name: deficits
description: "Sensory deficits on a 0.02 rad toes-up platform tilt: a rigid stance on a finite foot"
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
  tilt:
    mode: prescribed
    profile: {type: smooth_ramp, from: 0, to: 0.02, start: 1, duration: 1}   # toes up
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
initial:
  q: {xf: 0, yf: 0, thf: 0, ankle: 0}
simulation:
  end_time: 10
  output_interval: 0.01
  stop_when: [{column: thf, above: 0.2, below: -0.2}]   # the foot tips: a fall
