# A short slice of the operating day (issue 15) on the two-track line: the service plan
# data/service/two_track_morning.yaml, the peak's forecast (scenarios/forecasts/
# morning_peak_slice.csv: the 08:00 slot of morning_peak.csv from t = 0) and five single
# vehicles in service, empty at the start, each dispatched station by station by the ATS
# with the dwell of its passengers (ats/README.md, "Passengers"). Three units run up
# (from A-up, B-up and C-up), two down (from D-down and B-down), as the plan's
# fleet_at_start. In 200 s every unit stops twice: at its first stop the passengers who
# came since t = 0 board, at its second some alight and more board; the loads change the
# vehicles' masses (vehicles/*.csv, mass_kg). System test: tests/system/test_morning_peak.cpp.
name: morning_peak_slice
description: "Two-track line, a few minutes of the morning peak: five units in service boarding and alighting passengers at their stops"
period_s: 0.01
duration_s: 200
seed: 15
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/two_track_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
service_plan: ../data/service/two_track_morning.yaml
day_forecast: forecasts/morning_peak_slice.csv
vehicles:
  - {id: V1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 200,
     start_station: A-up, destination_station: B-up, departure_time_s: 5, profile: ato}
  - {id: V2, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 200,
     start_station: B-up, destination_station: C-up, departure_time_s: 5, profile: ato}
  - {id: V3, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 200,
     start_station: C-up, destination_station: D-up, departure_time_s: 5, profile: ato}
  - {id: V4, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 200,
     start_station: D-down, destination_station: C-down, departure_time_s: 5, profile: ato}
  - {id: V5, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 200,
     start_station: B-down, destination_station: A-down, departure_time_s: 5, profile: ato}
