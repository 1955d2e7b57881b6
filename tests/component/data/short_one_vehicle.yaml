# Component tests: the one-vehicle scenario cut to 3 s (300 steps of 10 ms).
name: short_one_vehicle
description: "V1 leaves A under ATO; 3 s only, for the in-process node tests"
period_s: 0.01
duration_s: 3
seed: 7
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../../../data/lines/reference_line.yaml
controller: ../../../data/controllers/vobc_default.yaml
vehicles:
  - id: V1
    vehicle: ../../../data/vehicles/straddle_short.yaml
    load_kg: 4000
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: ato
