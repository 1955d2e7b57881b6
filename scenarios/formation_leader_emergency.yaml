# The leader of a formation brakes in emergency at speed: F1 = V1, V2, V3 (three
# loads) from A to B on the ATO profile; V1's driver applies the emergency brake at
# 80 s, when a single vehicle on this profile cruises at its top speed, 21.5 m/s near
# 1400 m (one_vehicle_ato.yaml). The followers must stop behind it without collision
# (Eq. 9). Once stopped, the formation resumes (an emergency brake releases at
# standstill) and runs on to B. duration_s: V1 stops about 17 s after the request
# (1 s idle time, 1.4 m/s^2), the formation reaches B about 40 s later.
name: formation_leader_emergency
description: "F1 = V1 1500 kg, V2 4000 kg, V3 8000 kg, A to B on ATO, V1 emergency stop at 80 s"
period_s: 0.01
duration_s: 150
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
    profile: ato
    emergency_stop_at_s: 80
  - id: V2
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 4000
  - id: V3
    vehicle: ../data/vehicles/straddle_short.yaml
    load_kg: 8000
formations:
  - {id: F1, members: [V1, V2, V3]}
