# One vehicle from A to B driven by the ATO profile (line speed limits and the
# station stop). Format: docs/configuration.md.
name: one_vehicle_ato
description: "V1, half payload, A to B on the ATO profile, stop and dwell at B"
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
    profile: ato
