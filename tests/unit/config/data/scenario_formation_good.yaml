# Good fixture: two formations and a lone vehicle; the leader of F1 is listed after
# its followers, V3 repeats the leader's start station and departure time, V1 has an
# emergency stop.
name: formation_good
description: "F1 = V1, V2, V3 A-B; V4 alone B-C; F2 = V5, V6 C-D"
period_s: 0.01
duration_s: 180
seed: 1
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../../../../data/lines/reference_line.yaml
controller: ../../../../data/controllers/vobc_default.yaml
vehicles:
  - id: V3
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 8000
    start_station: A
    departure_time_s: 0.0
  - id: V2
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 4000
  - id: V1
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 1500
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: speed_curve
    speed_curve: ../../../../data/curves/leader_A_to_B.csv
    emergency_stop_at_s: 40
  - id: V4
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 0
    start_station: B
    destination_station: C
    departure_time_s: 0
    profile: ato
  - id: V5
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 2000
    start_station: C
    destination_station: D
    departure_time_s: 10
    profile: ato
  - id: V6
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 3000
    profile: ato
formations:
  - {id: F1, members: [V1, V2, V3]}
  - {id: F2, members: [V5, V6]}
