# The operating day's morning (issue 15) on the two-track line, 06:00-09:00 (t = 0 is
# 06:00, the plan's day_start_s): the service plan data/service/two_track_morning.yaml,
# the day's forecast scenarios/forecasts/morning_peak.csv (15-minute slots, Kp of the
# passengers' arrivals and of the ATS's judgments; a live ifom_forecast overrides it from
# its valid time) and a fleet of twelve vehicles: six single vehicles in service at the
# start, empty, until the plan's last departures (up 08:50 = 10200 s, down 08:53 = 10380
# s), then on to their terminal platform, and six parked in the depots (V7-V9 at U1-U3 on
# DEPOT-U, V10-V12 at D1-D3 on DEPOT-D; the line has twelve stabling points, U4-U6 and
# D4-D6 free for the units withdrawn). The ATS dispatches the units station by station
# with their passengers' dwell and the plan's headway hold, changes their masses at
# every stop, judges Kc from the service run and carries its decisions out (ats/README.md,
# "Regrouping in a service plan's day"): depot vehicles enter service as demand rises,
# units leave service at terminal or depot-side platforms (every passenger off) and park
# as it falls. About 3 hours of simulated time: launch_scripts/operating_day.sh (its
# report beside it; the recordings are large, ifom_validate estimates about 12 GB: pass
# --allow-large-recordings if the disk is short).
name: morning_peak
description: "Two-track line, 06:00-09:00: twelve vehicles, six in service at the start and six in the depots, with the morning's passengers from the day's forecast"
period_s: 0.01
duration_s: 10800
seed: 15
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/two_track_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
service_plan: ../data/service/two_track_morning.yaml
day_forecast: forecasts/morning_peak.csv
vehicles:
  - {id: V1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 10200,
     start_station: A-up, destination_station: B-up, departure_time_s: 5, profile: ato}
  - {id: V2, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 10200,
     start_station: B-up, destination_station: C-up, departure_time_s: 5, profile: ato}
  - {id: V3, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 10200,
     start_station: C-up, destination_station: D-up, departure_time_s: 5, profile: ato}
  - {id: V4, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 10380,
     start_station: D-down, destination_station: C-down, departure_time_s: 5, profile: ato}
  - {id: V5, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 10380,
     start_station: B-down, destination_station: A-down, departure_time_s: 5, profile: ato}
  - {id: V6, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 10380,
     start_station: C-down, destination_station: B-down, departure_time_s: 5, profile: ato}
  - {id: V7, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U1}
  - {id: V8, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U2}
  - {id: V9, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U3}
  - {id: V10, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: D1}
  - {id: V11, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: D2}
  - {id: V12, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: D3}
