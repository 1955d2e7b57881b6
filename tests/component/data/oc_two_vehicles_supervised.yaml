# Component test of the OC with supervision: it waits for the ATS's route-request
# markers (ats_cycle_s 1 s = 10 steps). Two vehicles on tests/component/data/oc_line.yaml,
# 10 s of 100 ms steps. The test plays the plants (it writes the states) and the ATS.
name: oc_two_vehicles_supervised
description: "V1 and V2 near switch S1; the OC waits for the ATS's request markers"
period_s: 0.1
duration_s: 10
seed: 7
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: oc_line.yaml
controller: ../../../data/controllers/vobc_default.yaml
supervision: ../../../data/supervision/ats_default.yaml
vehicles:
  - {id: V1, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: B, destination_station: C, departure_time_s: 0, profile: ato}
  - {id: V2, vehicle: ../../../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: A, destination_station: B, departure_time_s: 0, profile: ato}
