# Three vehicles of different loads in single vehicle operation mode, each on its
# own interstation (A-B, B-C, C-D), so they never interact. Format:
# docs/configuration.md.
name: three_vehicle_svom
description: "V1 A-B light load, V2 B-C half payload, V3 C-D full payload; SVOM, ATO profile"
period_s: 0.01
duration_s: 150
seed: 3
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - id: V1
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 1500
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: ato
  - id: V2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 4000
    start_station: B
    destination_station: C
    departure_time_s: 0
    profile: ato
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
    start_station: C
    destination_station: D
    departure_time_s: 0
    profile: ato
