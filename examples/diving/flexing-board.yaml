# A springboard from its length, section and material (docs/diving.md): an aluminium board
# (E = 69 GPa) 4.8 m from fulcrum to tip, whose hollow section has I = 2.7e-6 m^4 and whose mass
# is 55 kg. Its first bending mode is the tip on a spring, k = 3 E I / l^3 = 5053.7 N/m, carrying
# (33/140) 55 = 12.96 kg, and the tip turns with its deflection d by 3 d / (2 l): pressed down,
# the tip faces back towards the fulcrum. A rigid 60 kg diver like bounce.yaml's stands on it,
# pressed 0.25 m below the static deflection and released. As the tip rises it turns forward
# (counter-clockwise), swinging the diver's centre of mass back: the heel unloads at once, the
# diver rides up on the ball of the foot, which slips and leaves at 0.2711 s, the diver turning
# backwards.
name: flexing-board
description: "A springboard from E, I, l and its mass: the tip turns as it deflects, and the diver takes off"
subsystems:
  - name: board
    # the tip's frame on the board's top face, at the unloaded board's height; the mass is the
    # springboard's (its equivalent), so the body has none of its own
    bodies: [{name: tip, mass: 0, inertia: 0}]
    joints:
      - type: floating
        child: tip
        coordinates: {y: yt}
        at: [0, 0]
        springboard:
          length: 4.8
          modulus: 69e9
          second_moment: 2.7e-6
          mass: 55
          # pressed A = 0.25 m below the static deflection (60 + 12.96) g / k = 0.14162 m
          start: -(72.964 * 9.81 / 5053.7) - 0.25
  - name: diver
    # one rigid body, its frame at its centre of mass, 1.0 m above the soles
    bodies: [{name: diver, mass: 60, inertia: 10}]
    joints: [{type: floating, child: diver, coordinates: [xd, yd, thd]}]
    points:
      - {name: heel, body: diver, at: [-0.1, -1.0]}
      # a long stance forward: square to the pressed tip, the diver leans back with it, its
      # centre of mass 0.12 m ahead of the middle of the heel and the ball of the foot
      - {name: toe, body: diver, at: [0.3, -1.0]}
world: {gravity: 9.81}
contacts:
  - {name: heel, surface: tip, at: [-0.1, 0], friction_static: 1}
  - {name: toe, surface: tip, at: [0.3, 0], friction_static: 1}
initial:
  # square to the pressed tip, s = -(72.964 g / k) - 0.25 = -0.39162 m, which is turned by
  # 0.3125 s: the diver's centre of mass 1 m along the tip's normal from its origin
  q: {xd: -sin(0.3125 * (-(72.964 * 9.81 / 5053.7) - 0.25)),
      yd: -(72.964 * 9.81 / 5053.7) - 0.25 + cos(0.3125 * (-(72.964 * 9.81 / 5053.7) - 0.25)),
      thd: 0.3125 * (-(72.964 * 9.81 / 5053.7) - 0.25)}
simulation:
  end_time: 0.6
  output_interval: 0.001
  integrator: cvode-bdf
  rtol: 1e-10
  atol: 1e-12
  energy_accounting: true
