# The reference formation (three_vehicle_ifom.yaml) over a poor V2V channel: every link
# loses 20 % of the samples and delays the rest by 100 ms (10 periods), seeded
# (docs/configuration.md, "V2V channel"; docs/v2v_channel.md). 40 s: the start and the
# acceleration to about 17 m/s, where the time gap is still short; the system test runs
# it twice (byte-identical recordings) and checks Eq. 10 and L_safe from the CSVs.
name: three_vehicle_ifom_v2v_lossy
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg from A, IFOM, V2V 20 % loss and 100 ms delay, 40 s"
period_s: 0.01
duration_s: 40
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
v2v_channel: {seed: 1, loss_probability: 0.2, delay_s: 0.1}
