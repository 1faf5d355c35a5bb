, point: foot3, at: [-sin(pi/4), 0]}
controller:
  type: hip-pd
  kp: 400
  kd: 40
initial:
  # torso centre of mass above the hip at (0, cos(pi/4)), all at rest
  q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation:
  end_time: 10
  # the paper's df
  rtol: 1e-9
  atol: 1e-1# Paper case 2 (docs/paper-biped.m, point: foot3, at: [-sin(pi/4), 0]}
controller:
  type: hip-pd
  kp: 400
  kd: 40
initial:
  # torso centre of mass above the hip at (0, cos(pi/4)), all at rest
  q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}
simulation:
  end_time: 10
  # the paper's df
  rtol: 1e-9
  atol: 1e-11
