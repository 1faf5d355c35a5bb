# A surfer standing still on a floating board in an irregular sea (docs/surf.md): significant
# height 1 m and peak period 8 s, a swell: Pierson-Moskowitz (gamma 1, as DNV-RP-C205 gives for
# Tp / sqrt(Hs) = 8). The board, 2.1 m long and 0.55 m wide,
# floats on its waterplane: buoyancy restores its heave and pitch towards the surface under it,
# with strip theory's added mass and a fifth of critical damping. The surfer is a rigid person
# whose feet stand on the deck through friction: they hold while the deck's gravito-inertial
# load leans less than atan(0.3 / 0.8) = 0.36 rad from its normal. The recorded `wave.elevation`
# and `wave.slope` are the sea under the board.
name: surf-standing
description: "A rigid surfer on a floating board in a Pierson-Moskowitz sea, Hs 1 m, Tp 8 s"
subsystems:
  - name: board
    # its frame at the centre of floatation, on the static waterline; the deck 5 cm above
    bodies: [{name: board, mass: 6, inertia: 6 * 2.1^2 / 12}]
    joints:
      - type: floating
        child: board
        coordinates: [xs, ys, ths]
        floats:
          sea: {hs: 1, tp: 8, gamma: 1, components: 200, seed: 3}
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
  end_time: 60
  output_interval: 0.05
