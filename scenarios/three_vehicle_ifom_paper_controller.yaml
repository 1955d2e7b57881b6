# The paper's reference scenario (Section 6) with the paper's follower law alone:
# three_vehicle_ifom.yaml with data/controllers/vobc_paper_apf.yaml, where the followers
# drive by u = k1 tanh(D_v - d_ij) + k2 tanh(v_i - v_j), d_ij = d_stop + v_j t_s, bounded
# by Eq. 26 only (no feed-forward, no reference above Eq. 9, no closing cap, no jerk
# limit) and the leader has the same comfort limits as the followers. The protection
# (Eq. 9-10, speed limits, authority) is on: where the paper's law leaves less than
# Eq. 9, the protection brakes and the report shows it (docs/evaluation.md).
name: three_vehicle_ifom_paper_controller
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg, A to B, IFOM, the paper's APF law alone"
period_s: 0.01
duration_s: 135
seed: 3
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_paper_apf.yaml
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
