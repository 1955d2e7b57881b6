# For the benchmark only: the reference scenario (three_vehicle_ifom.yaml) without
# supervision parameters, so the ATS makes no judgments and the VOBCs do not wait for
# its marker (docs/performance.md, "Supervision in the loop"). Otherwise the same:
# formation F1 = V1, V2, V3 with three different loads from A to B, the leader V1 on
# the external speed curve, the followers on the artificial potential field behind it.
# The followers start d_stop behind the member ahead and take the leader's journey.
# duration_s: the leader alone stops at B at about 124 s (one_vehicle.yaml), the
# followers a few seconds later.
name: three_vehicle_ifom_unsupervised
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg, A to B on the leader's speed curve, IFOM"
period_s: 0.01
duration_s: 135
seed: 3
environment: {gravity_mps2: 9.81, air_density_kgpm3: 1.225, wind_speed_mps: 0.0}
line: ../data/lines/reference_line.yaml
controller: ../data/controllers/vobc_default.yaml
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
