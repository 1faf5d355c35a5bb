# The surfer of standing.yaml in a steeper sea (docs/surf.md): JONSWAP with significant height
# 3 m and peak period 7 s, within JONSWAP's range (3.6 sqrt(Hs) < Tp < 5 sqrt(Hs)). The board
# pitches and heaves hard enough to tip the surfer's gravito-inertial load past the front foot:
# the back foot leaves the deck at 0.920 s, a real separation, and the surfer pivots on the front
# foot.
name: surf-steep-sea
description: "A steep sea, Hs 3 m, Tp 7 s, lifts the surfer's back foot off the board"
subsystems:
  - name: board
    # its frame at the centre of floatation, on the static waterline; the deck 5 cm above
    bodies: [{name: board, mass: 6, inertia: 6 * 2.1^2 / 12}]
    joints:
      - type: floating
        child: board
        coordinates: [xs, ys, ths]
        floats:
          sea: {hs: 3, tp: 7, gamma: 3.3, components: 200, seed: 3}
          length: 2.1
          beam: 0.55
  - name: surfer
    # rigid: 75 kg, the centre of mass 0.8 m over the feet, which stand 0.6 m apart along the
    # board (a surfer stands across it); 10 kg m^2 about the centre of mass
    bodies: [{name: surfer, mass: 75, inertia: 10, com: [0, 0.8]}]
    joints: [{type: floating, child: surfer, coordinates: [xr, yr, thr]}]
    points:
      - {name: front_foot, body: surfer, at: [0.3, 0]}
      - {name: back_foot, body: surfer, at: [-0.3, 0]}
contacts:
  - {name: front_foot, point: front_foot, surface: board, at: [0.3, 0.05], friction_static: 0.8}
  - {name: back_foot, point: back_foot, surface: board, at: [-0.3, 0.05], friction_static: 0.8}
initial:
  # the board starts on the sea's surface and pitch; the feet are put onto its deck
  q: {yr: 0.05}
  project: true
simulation:
  end_time: 2
  output_interval: 0.05
