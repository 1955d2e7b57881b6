# The ATS regroups the fleet from the operators' forecasts (seed paper Section 2, Fig. 2):
# formation F1 = V1, V2 stands at A; P1 and P2 are parked behind it on the main track.
# Replay scenarios/forecasts/regrouping_day.csv into the run (launch_scripts/
# regrouping_day.sh does both): demand rises at 20 s, the ATS adds two vehicles, P1 and
# P2 join F1 at A before it departs at 40 s; demand falls at 90 s, the ATS withdraws two:
# the rear members leave F1 on the move, open the gap to single-vehicle spacing, stop at
# B and park there; F1 (V1, V2) runs on to C.
# The line has one running direction and no dispatch from the depot yet: parked
# vehicles stand on the main track (ats/README.md, limits).
name: regrouping_day
description: "F1 = V1, V2 at A, P1 and P2 parked behind; the ATS adds and withdraws them from the forecasts"
period_s: 0.01
duration_s: 300
seed: 11
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - id: V1
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 3000
    start_station: A
    destination_station: C
    departure_time_s: 40
    profile: ato
  - id: V2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 5000
  - id: P1
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 2000
    parked_at_m: 150
  - id: P2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 6000
    parked_at_m: 120
formations:
  - {id: F1, members: [V1, V2]}
