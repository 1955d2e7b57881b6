# Component test of the ATS: F1 = V1, V2 at B on tests/component/data/oc_line.yaml, P1
# parked behind them, 15 s of 100 ms steps with the default supervision (judged every
# 10 s, orders 2 s after their judgment). The test plays the plants (it writes the
# vehicles' states), the OC (its route-status markers) and an operator (a forecast).
name: ats_regrouping
description: "F1 = V1, V2 at A, P1 parked; a forecast above the capacity adds P1"
period_s: 0.1
duration_s: 15
seed: 7
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: oc_line.yaml
controller: ../../../data/controllers/vobc_default.yaml
supervision: ../../../data/supervision/ats_default.yaml
vehicles:
  - {id: V1, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: B, destination_station: C, departure_time_s: 14, profile: ato}
  - {id: V2, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000}
  - {id: P1, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     parked_at_m: 300}
formations:
  - {id: F1, members: [V1, V2]}
