# A short slice of the operating day (issue 15) on the two-track line: the service plan
# data/service/two_track_morning.yaml, a demand rising in the up direction and falling
# in the down direction after the first minute (scenarios/forecasts/morning_peak_slice.csv),
# two single vehicles in service (V1 from A-up, V4 from D-down), empty at the start, and
# three parked in the depots (V6 at U1 and V7 at U2 on DEPOT-U beside the up track, V8
# at D1 on DEPOT-D; the loader wants at least the plan's fleet_at_start, 5, in all),
# each unit dispatched station by station by the ATS with the dwell of its passengers
# (ats/README.md, "Passengers"). At 60 s the ATS judges up short of capacity: V6 enters
# service from the depot to C-up (the depot that exits onto the up track first); and
# down in excess: V4 leaves service at its next withdrawal platform, C-down (every
# passenger off, none on) and parks on DEPOT-D. 300 s: the system test's wall time
# (tests/system/test_morning_peak.cpp); the issue's 20 minutes take about 9 minutes of
# wall time with eight vehicles on the shared machine.
name: morning_peak_slice
description: "Two-track line, five minutes of the morning: two units in service and three in the depots, one vehicle added from the depot as demand rises, one unit withdrawn as it falls"
period_s: 0.01
duration_s: 300
seed: 15
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/two_track_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
service_plan: ../data/service/two_track_morning.yaml
day_forecast: forecasts/morning_peak_slice.csv
vehicles:
  - {id: V1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 300,
     start_station: A-up, destination_station: B-up, departure_time_s: 5, profile: ato}
  - {id: V4, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 300,
     start_station: D-up, destination_station: D-down, departure_time_s: 5, profile: ato}
  - {id: V6, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U1}
  - {id: V7, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U2}
  - {id: V8, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: D1}
