# Hubbard's skateboard, frontal plane (docs/skateboard.md): a rigid 70 kg rider, centre of mass
# 1.0 m above the roll axis, 10 kg m^2 about it, on a massless board whose trucks resist the
# roll with 300 N m/rad and steer by tan(45 deg) per radian of roll over a 0.45 m wheelbase.
# Standing still the rider falls over: m g h = 686.7 N m/rad exceeds the trucks' 300. Rolling at
# v, the board turns into the lean and the turn's inertial load stands the rider up; above the
# critical speed v_c = sqrt((m g h - k) L / (2 m h tan(lambda))) = 1.1149 m/s the straight run
# is stable. `sepdyn analyze` finds it (critical_speed_m_s in analysis.json). The run: 2 m/s,
# leaning 0.05 rad, the rider sways about upright.
name: skateboard-critical-speed
description: "A rigid rider on a skateboard at 2 m/s: lean steering stands the rider up above 1.115 m/s"
model:
  builtin: skateboard-frontal
  rider: rigid
  parameters:
    rider_mass: 70
    rider_com_height: 1.0
    rider_inertia: 10
    board_mass: 0
    board_inertia: 0
    truck_stiffness: 300
    truck_damping: 0
    pivot_angle: 45 * pi / 180
    wheelbase: 0.45
    speed: 2
    g: 9.81
initial:
  q: {roll: 0.05}
simulation:
  end_time: 5
  output_interval: 0.01
