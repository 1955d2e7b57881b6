# Bad fixture: the line's wheel lines are not under the vehicle's running tyres
name: one_vehicle
description: "V1, half payload, A to B on the external speed curve, stop and dwell at B"
period_s: 0.01
duration_s: 180
seed: 1
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: line_surface_wheel_lines_0_5.yaml
controller: ../../../../data/controllers/vobc_default.yaml
vehicles:
  - id: V1
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 100
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: speed_curve
    speed_curve: ../../../../data/curves/leader_A_to_B.csv
