# Convergence in the control period (docs/evaluation.md, "Convergence"):
# three_vehicle_ifom.yaml with the control period halved to 5 ms; everything else equal.
name: three_vehicle_ifom_5ms
description: "three_vehicle_ifom with a 5 ms control period (convergence check)"
period_s: 0.005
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
    load_kg: 4000
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
formations:
  - {id: F1, members: [V1, V2, V3]}
