# The reference formation F1 = V1, V2, V3 (three_vehicle_ifom.yaml), and the middle
# vehicle's plant, the simulated vehicle itself, crashes at 5 s (docs/design.md,
# "Faults"): without it nobody can say where V2 is, so the run ends at once as failed,
# naming plant.V2 (tests/system/test_faults.cpp). 10 s of the 135 s of the reference run.
name: fault_plant_crash
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg from A; plant.V2 crashes at 5 s"
period_s: 0.01
duration_s: 10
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
  - {at_s: 5, process: plant.V2, kind: crash}
