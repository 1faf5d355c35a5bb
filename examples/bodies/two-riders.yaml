# Two subsystems of the built-in biped on one platform whose spin is dynamic (Eq. 14): a 200
# kg m^2 platform whose servo tracks a spin-up of the rate from 0 to 1 rad/s over 10 s. Rider 1
# stands 3 m from the axis, rider 2 1.5 m from it; each holds its torso up with the hip PD. The
# servo's load is the platform's and both bodies' inertia about the axis times the spin's
# acceleration: rider 2 adds its own, sum m (r + x)^2 + I_vert (docs/model.md).
name: two-riders
description: "Subsystems: two bipeds on a platform with a dynamic spin; the second rider loads the servo"
subsystems:
  - {name: rider1, builtin: paper-biped}
  - {name: rider2, builtin: paper-biped}
base:
  spin:
    mode: dynamic
    inertia: 200
    profile: {type: smooth_ramp, of: rate, from: 0, to: 1, start: 0, duration: 10}
    servo: {gain: 1e5, kp: 1, ki: 0, kd: 1}
contacts:
  - {name: rider1/foot2, point: rider1/foot2, at: [sin(pi/4), 0]}
  - {name: rider1/foot3, point: rider1/foot3, at: [-sin(pi/4), 0]}
  - {name: rider2/foot2, point: rider2/foot2, at: [-1.5 + sin(pi/4), 0]}
  - {name: rider2/foot3, point: rider2/foot3, at: [-1.5 - sin(pi/4), 0]}
controller:
  - {type: hip-pd, subsystem: rider1, kp: 400, kd: 40}
  - {type: hip-pd, subsystem: rider2, kp: 400, kd: 40}
initial:
  q:
    rider1/x: 0
    rider1/y: cos(pi/4) + 0.28
    rider1/th2: 3*pi/4
    rider1/th3: 5*pi/4
    rider2/x: -1.5
    rider2/y: cos(pi/4) + 0.28
    rider2/th2: 3*pi/4
    rider2/th3: 5*pi/4
simulation:
  end_time: 10
  output_interval: 0.01
  integrator: cvode-bdf
  rtol: 1e-9
  atol: 1e-11
