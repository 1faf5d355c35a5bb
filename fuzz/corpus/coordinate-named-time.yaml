subsystems:
  - name: block
    bodies: [{name: block, mass: 1, inertia: 0.1}]
    joints: [{type: floating, child: block, coordinates: [time, y, a]}]
