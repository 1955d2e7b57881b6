# A formation of eight, the controller's max_formation_size: V1..V8 with loads from
# 0 to 8000 kg, from B to C on the ATO profile, across the R 200 m curve (60 km/h),
# the +40 per mille gradient and tunnel T1. Standing at B the formation is
# 8 x 13.5 m + 7 x 5 m = 143 m long: V8's rear starts at 1657 m. duration_s: a
# single vehicle on this profile stops at C at about 118 s; the formation a few
# seconds later (assumed, check once the follower runs).
name: eight_vehicle_ifom
description: "F1 = V1..V8, loads 0-8000 kg, B to C on ATO through curves, grades and a tunnel, IFOM"
period_s: 0.01
duration_s: 140
seed: 8
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - id: V1
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 2000
    start_station: B
    destination_station: C
    departure_time_s: 0
    profile: ato
  - id: V2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 0
  - id: V4
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 6000
  - id: V5
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 3000
  - id: V6
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
  - id: V7
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 1000
  - id: V8
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 5000
formations:
  - {id: F1, members: [V1, V2, V3, V4, V5, V6, V7, V8]}
