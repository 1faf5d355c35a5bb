subsystems:
  - name: stick
    bodies: [{name: stick, mass: 0, inertia: 0}]
    joints: [{type: floating, child: stick, coordinates: [x, y, a]}]
