# The first 15 s of the paper's reference run (three_vehicle_ifom.yaml, everything else
# equal): the formation F1 leaves A; the cross-host system tests (tests/system/
# test_hosts.cpp, docs/deployment.md) compare its recordings on one host and across two.
name: three_vehicle_ifom_15s
description: "three_vehicle_ifom cut to its first 15 s (cross-host tests)"
period_s: 0.01
duration_s: 15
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
    profile: speed_curve
    speed_curve: ../data/curves/leader_A_to_B.csv
  - id: V2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 4000
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
formations:
  - {id: F1, members: [V1, V2, V3]}
