model: {builtin: paper-biped}
base: {spin: {mode: prescribed, profile: {type: constant_rate, rate: 1.0}}}
contacts:
  - {name: foot2, point: foot2, at: [sin(pi/4), 0]}
  - {name: foot3, point: foot3, at: [-sin(pi/4), 0]}
controller: {type: hip-pd, kp: 400, kd: 40}
initial: {q: {x: 0, y: cos(pi/4) + 0.28, th1: 0, th2: 3*pi/4, th3: 5*pi/4}}
simulation: {end_time: 1, integrator: odeint-dopri5, rtol: 1e300, atol: 1e300}
