# Circulation on the two-track line (issue 15): three single vehicles and one formation
# of two in service, dispatched by the ATS station by station (ats/core service.hpp),
# round the loop beyond A and on across the wrap onto UP, and after service_until_s on
# to the next terminal platform (D-up or A-down), where each stands. A lap is 6080 m
# with 8 stops of 30 s: about 850 s (a leg of 800 m takes about 70 s and its dwell
# 30 s). To stay short (about 2 minutes of wall time on two cores) every unit starts on
# DOWN or in LOOP-A and the run ends once each has crossed the wrap (its lap counter 1),
# not after a full lap: V2 starts in LOOP-A and crosses first, V1 follows it from A-down
# (held behind it at A-up while it dwells), F1 from B-down, V3 from C-down last (about
# 250 s: three legs and dwells, then the 400 m to the wrap).
name: circulation
description: "Two-track line: three vehicles and a formation of two in service, dispatched station by station by the ATS across the wrap from the loop beyond A onto UP"
period_s: 0.01
duration_s: 280
seed: 15
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/two_track_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - {id: V1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 3000, service_until_s: 200,
     start_station: A-down, destination_station: A-up, departure_time_s: 5, profile: ato}
  - {id: V2, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 4000, service_until_s: 200,
     start_m: 5960, destination_station: A-up, departure_time_s: 5, profile: ato}
  - {id: V3, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 5000, service_until_s: 200,
     start_station: C-down, destination_station: B-down, departure_time_s: 5, profile: ato}
  - {id: V4, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 2000, service_until_s: 200,
     start_station: B-down, destination_station: A-down, departure_time_s: 5, profile: ato}
  - {id: V5, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 6000}
formations:
  - {id: F1, members: [V4, V5]}
