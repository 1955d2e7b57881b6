# fault_vobc_crash.yaml with a stall instead of a crash: the middle vehicle's VOBC stops
# answering at 30 s while it goes on running (its node's thread blocks as in a deadlock,
# its middleware answers heartbeats; docs/design.md, "Faults"). Every other node ends up
# waiting for it; the launcher's stall rule ends it (status 150), and V2's plant and V3's
# VOBC react as to a crash. Same bytes run after run (tests/system/test_faults.cpp).
name: fault_vobc_stall
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg from A; vobc.V2 stalls at 30 s"
period_s: 0.01
duration_s: 50
seed: 3
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_default.yaml
supervision: ../data/supervision/ats_default.yaml
vehicles:
  - id: V1
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 1500
    start_station: A
    destination_station: B
    departure_time_s: 0
    profile: speed_curve
    speed_curve: ../data/curves/leader_A_to_B.csv
  - id: V2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 4000
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
formations:
  - {id: F1, members: [V1, V2, V3]}
faults:
  - {at_s: 30, process: vobc.V2, kind: stall}
