# A scripted operating day on the two-track line (data/lines/two_track_line.yaml: up
# track A -> D, down track D -> A, turning loops beyond both terminals, a depot of two
# storage tracks between the main tracks: DEPOT-U beside the up track, DEPOT-D beside the
# down track, each connected by an entry and an exit switch). The operators' forecasts
# (scenarios/forecasts/two_track_day.csv, replayed by launch_scripts/two_track_day.sh)
# drive the ATS:
# - F1 = V1, V2 runs up from B to C; P1 and P2 stand in the depot on DEPOT-U. Demand up
#   rises at 60 s: the ATS adds two; P1 and P2 come out through switch W2 (the OC throws
#   it for them once F1 has passed it) and join F1 as its rear at C.
# - F2 = V3, V4, V5 runs from D (up platform) through the turning loop and down to A.
#   Demand down falls at 90 s: the ATS withdraws two; V5 and V4 leave F2, open the gap
#   to single-vehicle spacing and divert through switch W3 (thrown for them once V3 has
#   passed it) onto DEPOT-D, where they park at the stabling points D1 and D2. V3 runs
#   on alone to A.
name: two_track_day
description: "Two-track line: depot vehicles join F1 on the up track, F2 turns at D, splits on the down track and its rear members park in the depot"
period_s: 0.01
duration_s: 260
seed: 12
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/two_track_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - {id: V1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 3000,
     start_station: B-up, destination_station: C-up, departure_time_s: 10, profile: ato}
  - {id: V2, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 5000}
  - {id: V3, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 4000,
     start_station: D-up, destination_station: A-down, departure_time_s: 10, profile: ato}
  - {id: V4, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 2000}
  - {id: V5, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 6000}
  - {id: P1, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 2500, parked_at: U1}
  - {id: P2, vehicle: ../data/vehicles/straddle_short.yaml, load_kg: 4500, parked_at: U2}
formations:
  - {id: F1, members: [V1, V2]}
  - {id: F2, members: [V3, V4, V5]}
