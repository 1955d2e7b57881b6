# A short rubber-tyred straddle-type vehicle (one car, two bogies). The seed paper
# (Du et al.) gives no vehicle parameters except v_max = 22 m/s and t_free = 1 s, so
# most values below are engineering estimates; each says so and how it was reasoned.
# Layout: every parameter is {value: <number>, source: <text>} (docs/configuration.md).
type_id: straddle_short
description: "Short rubber-tyred straddle vehicle, about 13.5 m, 16 t empty, 8 t payload"

length_m:
  value: 13.5
  source: "estimate: short single straddle car, cf. Hitachi small/medium-type monorail cars of about 13-15 m over body"
empty_mass_kg:
  value: 16000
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
min_curve_radius_m:
  value: 40
  source: "estimate: small straddle cars with short bogie spacing run radii down to about 40-50 m in depots and terminal loops (the two-track line's turning loops assume 40 m); a manufacturer's approved minimum radius would replace it"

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
  source: "rate asked by the load-weighed brake control; capped by the tyre adhesion and, where the file sets it, service_brake_max_force_N (not set here: with it our follower controller fails J and b of the heaviest follower, docs/evaluation.md, \"Brakes at load\") (common/braking.hpp). estimate: typical maximum service brake of metro vehicles 1.0-1.2 m/s2, cf. common metro service brake rates of 1.0-1.3 m/s2"
emergency_brake_deceleration_mps2:
  value: 1.4
  source: "rate asked by the load-weighed brake control; capped by the tyre adhesion and, where the file sets it, emergency_brake_max_force_N (not set here, see service_brake_deceleration_mps2) (common/braking.hpp). estimate: guaranteed emergency brake 1.3-1.5 m/s2 for rubber tyres on dry concrete, cf. metro emergency brake rates 1.2-1.5 m/s2"
tyre_adhesion_dry:
  value: 0.75
  source: "Wong, Theory of Ground Vehicles (4th ed.), Table 1.3: pneumatic tyres on dry asphalt and concrete, peak 0.8-0.9, sliding 0.75; the sliding value, as a locked or anti-slip-controlled brake may reach it"
tyre_adhesion_wet:
  value: 0.5
  source: "Wong, Theory of Ground Vehicles (4th ed.), Table 1.3: wet asphalt peak 0.5-0.7, sliding 0.45-0.6, wet concrete peak 0.8, sliding 0.7; 0.5 as a conservative value for a wet concrete beam"
service_brake_idle_time_s:
  value: 0.3
  source: "estimate: electric brake build-up delay of 0.2-0.5 s for a traction inverter"
emergency_brake_idle_time_s:
  value: 1.0
  source: "paper Section 3.1: t_free = 1 s"
command_deadline_s:
  value: 0.5
  source: "estimate: the vehicle's brake control holds the last command over lost command cycles and then brakes (cf. the sink time supervision of process data in IEC 61375-2-3); 0.5 s = the controllers' v2v_timeout_s, so that a formation follower, which notices the silent V2V of this vehicle after v2v_timeout_s, brakes no later than this vehicle does (Eq. 9 assumes both brake together; the scenario loader checks it); the paper gives no value"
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

# The multibody vertical/lateral model (Section 5.1, Eq. 27-28; docs/equations.md,
# "Multibody model"). Heights are above the beam's running surface (top), positive up;
# lateral distances are half spacings from the beam centreline. The paper gives none of
# these values: all are engineering estimates for a short straddle car (16 t empty) on
# a beam of 0.85 m width, each with its reasoning.
multibody:
  description: "car body + 2 bogies (lateral, vertical, roll, pitch each), air springs, 8 running tyres, guide and stabilizing wheels"
  bogie_mass_kg:
    value: 3000
    source: "estimate: straddle bogie with 2 motors, 4 running tyres and 6 side wheels, cf. monorail bogie masses of 2.5-4 t"
  body_roll_gyration_radius_m:
    value: 1.15
    source: "estimate: uniform box 2.9 m wide and 3.0 m high, sqrt((2.9^2 + 3.0^2) / 12) = 1.2 m, a little less for equipment near the roll axis"
  body_pitch_gyration_radius_m:
    value: 3.9
    source: "estimate: uniform body of 13.5 m, 13.5 / sqrt(12) = 3.9 m"
  bogie_roll_gyration_radius_m:
    value: 0.6
    source: "estimate: bogie frame about 2 m wide and 1.5 m high straddling the beam"
  bogie_pitch_gyration_radius_m:
    value: 0.7
    source: "estimate: bogie frame about 2.4 m long with the motors near the axles"
  bogie_half_spacing_m:
    value: 4.5
    source: "estimate: bogie centres 9.0 m apart on a 13.5 m car (overhang 2.25 m), cf. short monorail cars with 8-10 m bogie spacing"
  bogie_cg_height_m:
    value: 0.15
    source: "estimate: frame and motors above the beam top, side frames and stabilizing wheels below it"
  l_bz_m:
    value: 0.65
    source: "estimate: air springs on the bogie frame about 0.8 m above the beam top (paper Eq. 28: l_bz, secondary suspension above the bogie CG)"
  l_fz_m:
    value: 0.8
    source: "estimate: body CG about 1.6 m above the beam top (floor about 1.1 m), 0.8 m above the air springs (paper Eq. 28: l_fz)"
  air_spring_half_spacing_m:
    value: 0.6
    source: "estimate: two air springs per bogie 1.2 m apart on a frame about 2 m wide"
  secondary_vertical_stiffness_N_per_m:
    value: 350000
    source: "estimate: body bounce near 1 Hz at full load: 4 k = (2 pi 1.0)^2 x 18 t -> k = 0.18-0.35 MN/m per spring, cf. metro air springs 0.2-0.5 MN/m"
  secondary_vertical_damping_Ns_per_m:
    value: 25000
    source: "estimate: about 15-20 % of critical in body bounce (orifice damping of the air spring plus vertical dampers)"
  secondary_lateral_stiffness_N_per_m:
    value: 150000
    source: "estimate: air spring shear stiffness 0.1-0.2 MN/m, cf. metro air springs (lateral about 0.4 of vertical)"
  secondary_lateral_damping_Ns_per_m:
    value: 20000
    source: "estimate: lateral dampers about 20 kN s/m per bogie side, cf. metro secondary lateral dampers"
  running_tyre_half_spacing_m:
    value: 0.23
    source: "estimate: two running tyres side by side on each axle on a 0.85 m beam, tyre centres 0.46 m apart"
  running_tyre_stiffness_N_per_m:
    value: 1200000
    source: "estimate: nitrogen-filled truck-size tyre at about 1 MPa, cf. radial stiffness of 1-1.5 MN/m (Pacejka, Tire and Vehicle Dynamics)"
  running_tyre_damping_Ns_per_m:
    value: 2000
    source: "estimate: tyre damping a few per cent of critical, cf. 1-3 kN s/m for truck tyres"
  beam_half_width_m:
    value: 0.425
    source: "estimate: 0.85 m wide track beam, cf. Chongqing-type straddle monorail beams of 0.85 m"
  guide_wheels_per_bogie_side:
    value: 2
    source: "estimate: 4 guide wheels per bogie (front and rear on each side), as on Hitachi-type straddle bogies; the paper's Eq. 13 counts 4 (F_spre), one bogie's; this count also gives Eq. 13's n_s = 2 bogies x 2 sides x 2 = 8 (docs/equations.md)"
  guide_wheel_height_m:
    value: -0.35
    source: "estimate: guide wheels on the upper part of the beam sides, about 0.35 m below its top"
  guide_wheel_stiffness_N_per_m:
    value: 1000000
    source: "estimate: pneumatic guide tyre at high pressure, about 1 MN/m radial"
  guide_wheel_damping_Ns_per_m:
    value: 1000
    source: "estimate: tyre damping a few per cent of critical"
  stabilizing_wheels_per_bogie_side:
    value: 1
    source: "estimate: 2 stabilizing wheels per bogie (one on each side), as on Hitachi-type straddle bogies; the paper's Eq. 13 counts 2 (F_wpre), one bogie's; this count also gives Eq. 13's n_w = 2 bogies x 2 sides x 1 = 4 (docs/equations.md)"
  stabilizing_wheel_height_m:
    value: -1.05
    source: "estimate: stabilizing wheels near the lower edge of the bogie's side frames, about 1.05 m below the beam top"
  stabilizing_wheel_stiffness_N_per_m:
    value: 1000000
    source: "estimate: same tyre as the guide wheels"
  stabilizing_wheel_damping_Ns_per_m:
    value: 1000
    source: "estimate: tyre damping a few per cent of critical"
