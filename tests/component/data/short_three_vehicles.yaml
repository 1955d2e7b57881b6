# Component tests: three single vehicles at A, B and C of the reference line, 1.2 s only
# (120 steps of 10 ms, six cycles of the OC): the radar neighbour sets of V1 change
# twice (tests/component/test_nodes.cpp).
name: short_three_vehicles
description: "V1 at A, V2 at B, V3 at C, SVOM under ATO; 1.2 s only, for the in-process node tests"
period_s: 0.01
duration_s: 1.2
seed: 7
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../../../data/lines/reference_line.yaml
controller: ../../../data/controllers/vobc_default.yaml
vehicles:
  - {id: V1, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: A, destination_station: B, departure_time_s: 0, profile: ato}
  - {id: V2, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: B, destination_station: C, departure_time_s: 0, profile: ato}
  - {id: V3, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: C, destination_station: D, departure_time_s: 0, profile: ato}
