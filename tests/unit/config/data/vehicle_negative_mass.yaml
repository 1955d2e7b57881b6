# Bad fixture: negative empty mass
type_id: straddle_short
description: "Short rubber-tyred straddle vehicle, about 13.5 m, 16 t empty, 8 t payload"

length_m:
  value: 13.5
  source: "estimate: short single straddle car, cf. Hitachi small/medium-type monorail cars of about 13-15 m over body"
empty_mass_kg:
  value: -16000
  source: "estimate: about 1.2 t per metre for an aluminium body on two rubber-tyred bogies, cf. published tare masses of small straddle monorail cars (order 15-20 t)"
max_payload_kg:
  value: 8000
  source: "estimate: about 115 passengers (seats plus 6 standing per m2 on about 17 m2) at 70 kg, cf. EN 15663 design masses of 70-80 kg per passenger"
rotating_mass_factor:
  value: 1.08
  source: "estimate: typical rail vehicle value 1.06-1.10 (wheels, gears, motor rotors), cf. the 1.06-1.10 range commonly used in train performance calculations"
max_speed_mps:
  value: 22.0
  source: "paper Section 3.1: v_max = 22 m/s"

rolling_coefficient:
  value: 0.012
  source: "estimate: rubber tyres on a concrete beam 0.010-0.015, cf. Wong, Theory of Ground Vehicles, rolling resistance of pneumatic tyres on concrete"
guide_wheel_preload_N:
  value: 5000
  source: "estimate: a few kN per guide wheel against the beam side so the wheels never lift off, cf. straddle monorail bogie dynamics studies (preloads of several kN)"
stabilizing_wheel_preload_N:
  value: 3000
  source: "estimate: somewhat lower than the guide wheel preload, same reasoning"
drag_coefficient:
  value: 0.9
  source: "estimate: single short car with a rounded blunt nose, whole-vehicle C_D 0.8-1.0 referred to the frontal area, cf. Hucho, Aerodynamics of Road Vehicles (buses 0.6-0.8) and single rail cars"
frontal_area_m2:
  value: 8.5
  source: "estimate: body about 2.9 m wide and 2.9 m high above the beam top plus the skirt around the beam"
cornering_stiffness_N_per_rad:
  value: 960000
  source: "estimate: 8 running tyres (2 bogies x 2 axles x 2) of about 120 kN/rad each, cf. truck tyre cornering stiffness 100-200 kN/rad (Pacejka, Tire and Vehicle Dynamics)"
bogie_half_wheelbase_m:
  value: 0.75
  source: "estimate: bogie wheelbase about 1.5 m, cf. compact straddle monorail bogies"
tunnel_resistance_N_per_kN_per_m:
  value: 0.00013
  source: "paper Eq. 20: F_t = 0.00013 L_t, read as N per kN of weight per m of tunnel"

max_traction_force_N:
  value: 33000
  source: "estimate: 1.27 m/s2 on the effective full-load mass 1.08 x 24 t, i.e. about 1.15 m/s2 net of resistance on level track"
max_traction_power_W:
  value: 400000
  source: "estimate: 4 traction motors of 100 kW, constant force up to about 12 m/s, cf. rubber-tyred metro and monorail cars with 4 x 80-130 kW"

service_brake_deceleration_mps2:
  value: 1.2
  source: "estimate: typical maximum service brake of metro vehicles 1.0-1.2 m/s2, cf. common metro service brake rates of 1.0-1.3 m/s2"
emergency_brake_deceleration_mps2:
  value: 1.4
  source: "estimate: guaranteed emergency brake 1.3-1.5 m/s2 for rubber tyres on dry concrete, cf. metro emergency brake rates 1.2-1.5 m/s2"
service_brake_idle_time_s:
  value: 0.3
  source: "estimate: electric brake build-up delay of 0.2-0.5 s for a traction inverter"
emergency_brake_idle_time_s:
  value: 1.0
  source: "paper Section 3.1: t_free = 1 s"
command_deadline_s:
  value: 0.1
  source: "test"
max_regenerative_power_W:
  value: 450000
  source: "estimate: a little above the traction power rating; the rest of the brake effort is friction"

battery_capacity_J:
  value: 3.6e8
  source: "estimate: 100 kWh on-board energy store, cf. battery-equipped light rail vehicles of 50-200 kWh"
battery_initial_soc:
  value: 0.8
  source: "estimate: start of a service day, battery kept between 0.2 and 0.9"
battery_voltage_V:
  value: 750
  source: "estimate: nominal DC link of a light transit vehicle, cf. 750 V DC supply (IEC 60850)"
motor_efficiency:
  value: 0.92
  source: "estimate: induction motor with inverter 0.90-0.94"
transmission_efficiency:
  value: 0.97
  source: "estimate: single-stage gearbox 0.96-0.98"
auxiliary_power_W:
  value: 25000
  source: "estimate: HVAC, lighting, compressors and control of a short car, 15-35 kW"

radar_range_m:
  value: 200
  source: "estimate: 77 GHz long-range radar, cf. automotive long-range radars with 200-250 m range"
radar_noise_m:
  value: 0.1
  source: "estimate: 1-sigma range noise of a 77 GHz radar, cf. datasheet accuracies of 0.1-0.4 m"
odometry_noise_mps:
  value: 0.02
  source: "estimate: 1-sigma speed noise of a tachometer plus Doppler radar odometer"
