# The paper's reference scenario (Section 6) with the followers on the constant-time-gap
# CACC of Ploeg et al. (IEEE ITSC 2011): three_vehicle_ifom.yaml, but V2 and V3 name
# data/controllers/vobc_ploeg_cacc.yaml as their own controller (follower_law:
# ploeg_cacc, h = 0.7 s); the leader V1 keeps the scenario's vobc_default.yaml. The
# protection (Eq. 9-10, speed limits, authority) is the same for both laws. Compare with
# the reference run: ifom_report --compare RUN_A RUN_B (docs/evaluation.md).
name: three_vehicle_ifom_cacc
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg, A to B on the leader's speed curve, IFOM, followers on Ploeg et al.'s CACC"
period_s: 0.01
duration_s: 135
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
    controller: ../data/controllers/vobc_ploeg_cacc.yaml
    load_kg: 4000
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    controller: ../data/controllers/vobc_ploeg_cacc.yaml
    load_kg: 8000
formations:
  - {id: F1, members: [V1, V2, V3]}
