# Separation: the paper's biped, held in its double-support pose, is released 5 cm above a still
# platform. It falls freely, touches down on both feet at t = sqrt(2 h / g) = 0.1 s, and the
# plastic impact stops it: the kinetic energy lost equals M g h = 37 J.
name: drop
description: "Separation: the biped released 5 cm above a still platform lands on both feet"
model:
  builtin: paper-biped
contacts:
  - {name: foot2, point: foot2, at: [sin(pi/4), 0], mode: separated}
  - {name: foot3, point: foot3, at: [-sin(pi/4), 0], mode: separated}
controller: {type: hip-pd, kp: 400, kd: 40}
initial:
  q: {x: 0, y: cos(pi/4) + 0.28 + 0.05, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation:
  end_time: 1
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
