# Bad fixture: ats_cycle_s (1 s) and interlocking_cycle_s (0.2 s) are no whole multiples of period_s 0.03 s; the ATS cycle is checked first
name: parked_fixture
description: "parked fixture"
period_s: 0.03
duration_s: 180
seed: 1
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../../../../data/lines/reference_line.yaml
controller: ../../../../data/controllers/vobc_default.yaml
supervision: ../../../../data/supervision/ats_default.yaml
vehicles:
  - id: V1
    vehicle: ../../../../data/vehicles/straddle_short.yaml
    load_kg: 1500
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: ato
