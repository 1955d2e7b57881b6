# Bad fixture: V1 named twice in one formation
name: formation_fixture
description: "formation fixture"
period_s: 0.01
duration_s: 180
seed: 1
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../../../../data/lines/reference_line.yaml
controller: ../../../../data/controllers/vobc_default.yaml
vehicles:
  - id: V1
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 1500
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: ato
  - id: V2
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 4000
  - id: V3
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 4000
formations:
  - {id: F1, members: [V1, V2, V1]}
