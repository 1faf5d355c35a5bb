# Separation: a heaving platform throws the biped into the air and catches it again. The biped
# has no knee to push off with (its only actuators are hip torques, which sum to zero), so the
# push comes from the platform's own servo-driven heave y_b = A (1 - cos w t), A = 5 cm,
# w = 20 rad/s: on the way down the platform decelerates at up to A w^2 = 20 m/s^2 > g, the
# feet unload and lift off together, the body flies, and it lands again with a plastic impact
# and sticks; this repeats every heave. The hip co-activation holds the pose in flight. The
# legs stand nearly straight (feet 0.2 m apart) so that the feet lift off before they slide.
name: hop
description: "Separation: a heaving platform throws the biped up; flight, touchdown, impact, re-stick"
model:
  builtin: paper-biped
base:
  y:
    mode: prescribed
    profile: {type: sine, amplitude: -0.05, angular_frequency: 20, phase: pi/2, offset: 0.05}
contacts:
  - {name: foot2, point: foot2, at: [sin(0.1), 0], friction_static: 2, friction_kinetic: 2}
  - {name: foot3, point: foot3, at: [-sin(0.1), 0], friction_static: 2, friction_kinetic: 2}
controller:
  type: coactivation
  K: [300, 300, 200]
  L: [50, 50, 50]
  reference: {th1: 0, th2: pi - 0.1, th3: pi + 0.1}
initial:
  q: {x: 0, y: cos(0.1) + 0.28, th1: 0, th2: pi - 0.1, th3: pi + 0.1}
simulation:
  end_time: 2
  output_interval: 0.005
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
