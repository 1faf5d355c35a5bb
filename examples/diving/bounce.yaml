# A springboard's bounce (docs/diving.md): a rigid 60 kg diver stands on the board's tip, whose
# first bending mode is a 5 kg equivalent mass on a 5000 N/m spring (undamped). The tip is
# pressed 0.25 m below the static deflection and released. Board and diver rise together as one
# 65 kg mass on the spring, x = -A cos(omega t), omega = sqrt(k / (m + m_b)) = 8.7706 rad/s,
# until the diver's support vanishes: the common acceleration reaches -g, at
# cos(omega t) = -(m + m_b) g / (k A), t = 0.2401347 s, where the spring is at its natural
# length. The diver takes off at 1.88590 m/s, a real separation of both feet, and flies
# ballistically: its centre of mass rises 0.181275 m more (v^2 / 2 g). The run ends before the
# landing (0.63 s).
name: springboard-bounce
description: "A rigid diver on a springboard's tip, pressed 0.25 m and released, takes off at 0.2401 s"
subsystems:
  - name: board
    # the tip's equivalent mass; its frame on the board's top face, at the spring's natural length
    bodies: [{name: tip, mass: 5, inertia: 0.05}]
    joints:
      - type: floating
        child: tip
        coordinates: {y: yt}
        at: [0, 0]
        drive:
          yt:
            mode: dynamic
            stiffness: 5000
            # pressed A = 0.25 m below the static deflection (m + m_b) g / k = 0.12753 m
            profile: {type: constant, value: -(65 * 9.81 / 5000) - 0.25}
  - name: diver
    # the diver as one rigid body; its frame at its centre of mass, 1.0 m above the soles
    bodies: [{name: diver, mass: 60, inertia: 10}]
    joints: [{type: floating, child: diver, coordinates: [xd, yd, thd]}]
    points:
      - {name: heel, body: diver, at: [-0.1, -1.0]}
      - {name: toe, body: diver, at: [0.1, -1.0]}
world: {gravity: 9.81}
contacts:
  - {name: heel, surface: tip, at: [-0.1, 0], friction_static: 1}
  - {name: toe, surface: tip, at: [0.1, 0], friction_static: 1}
initial:
  q: {xd: 0, yd: 1.0 - (65 * 9.81 / 5000) - 0.25, thd: 0}
simulation:
  end_time: 0.6
  output_interval: 0.001
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
