# One vehicle from A to B on the leader's external speed curve (paper Section 6,
# leader only). Format: docs/configuration.md.
name: one_vehicle
description: "V1, half payload, A to B on the external speed curve, stop and dwell at B"
period_s: 0.01
duration_s: 180
seed: 1
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - id: V1
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 4000
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: speed_curve
    speed_curve: ../data/curves/leader_A_to_B.csv
