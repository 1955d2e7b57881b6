# The object controller and then the ATS crash, and the launcher restarts each
# (docs/design.md, "Faults"; oc/README.md and ats/README.md, "Restart"): the first two
# minutes of morning_peak_slice.yaml (two single vehicles in service, three parked; at
# 60 s the ATS orders V6 out of the depot onto the up track, the OC sets its route and
# throws the depot's exit switch; V1 stops at B-up at 76 s and its passengers board).
# The OC dies by SIGKILL at its first cycle at or after 62 s, while the switch moves; the
# ATS hangs at 80 s (SIGSTOP: alive and silent; the launcher ends it before it starts it
# again), with passengers waiting on the platforms and V4 on its way to withdraw.
# Each restarted node computes the cycles of its journal again and goes on at the cycle
# it died at, so the run records the same bytes as without the faults
# (tests/system/test_faults.cpp).
name: fault_wayside_crash
description: "Two-track line, the first two minutes of the morning slice; the OC crashes at 62 s while V6 leaves the depot, the ATS hangs at 80 s"
period_s: 0.01
duration_s: 120
seed: 15
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/two_track_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
service_plan: ../data/service/two_track_morning.yaml
day_forecast: forecasts/morning_peak_slice.csv
vehicles:
  - {id: V1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 120,
     start_station: A-up, destination_station: B-up, departure_time_s: 5, profile: ato}
  - {id: V4, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, service_until_s: 120,
     start_station: D-up, destination_station: D-down, departure_time_s: 5, profile: ato}
  - {id: V6, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U1}
  - {id: V7, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: U2}
  - {id: V8, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 0, parked_at: D1}
faults:
  - {at_s: 62, process: oc, kind: crash}
  - {at_s: 80, process: ats, kind: hang}
