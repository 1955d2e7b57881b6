# Good: data/lines/two_track_line.yaml with vehicles parked at stabling points and on the main track
name: two_track_fixture
description: "two-track fixture"
period_s: 0.01
duration_s: 180
seed: 1
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../../../../data/lines/two_track_line.yaml
controller: ../../../../data/controllers/vobc_default.yaml
vehicles:
  - {id: V1, vehicle: ../../../../data/vehicles/straddle_short.yaml, load_kg: 1500,
     start_station: A-up, destination_station: B-down, departure_time_s: 0, profile: ato}
  - {id: P1, vehicle: ../../../../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U1}
  - {id: P2, vehicle: ../../../../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: D1}
  - {id: P3, vehicle: ../../../../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at_m: 1460}
