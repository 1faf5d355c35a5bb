# Balance strategies (docs/human.md): the ankle strategy. The knee and the hip are held stiff
# (3000 N m/rad), so the person sways as one inverted pendulum about the ankle, whose PD
# (1500 N m/rad, 300 N m s/rad) does the work. The platform translates 2 cm backwards in half a
# second. summary.json's `strategy` measures the response: the ankle's share of the joint
# torques' changes (about 0.8 here), and how the centre of pressure follows the centre of mass.
# Compare strategy-hip.yaml and strategy-mixed.yaml on the same translation.
description: "Ankle strategy: stiff knee and hip, the ankle PD balances a 2 cm platform translation"
name: strategy-ankle
model:
  builtin: human-sagittal
  parameters: {height: 1.8, mass: 75}
base:
  x:
    mode: prescribed
    profile: {type: smooth_ramp, from: 0, to: -0.02, start: 0.5, duration: 0.5}
controller:
  type: linear
  gains:
    - {actuator: ankle_torque, coordinate: ankle, kp: 1500, kd: 300}
    - {actuator: knee_torque, coordinate: knee, kp: 3000, kd: 200}
    - {actuator: hip_torque, coordinate: hip, kp: 3000, kd: 200}
  reference: {ankle: -0.05, knee: 0.05, hip: -0.02}
initial:
  q: {ankle: -0.05, knee: 0.05, hip: -0.02}
simulation:
  end_time: 5
  output_interval: 0.01
  # a lost heel or toe ends the run: the controllers assume a flat foot
  stop_when: [{column: heel.normal, below: 1}, {column: toe.normal, below: 1}]
