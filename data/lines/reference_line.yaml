# Reference line for the IFOM simulator: a fictional 6.5 km straddle-type line with
# four stations. Between A and B (the paper's reference scenario, Section 6) it has
# three curves of different radii and three gradients, so vehicles a few tens of
# metres apart run in different environments. Chainage in metres along the main
# track, running direction A -> D. Format: docs/configuration.md.
id: reference_line
name: "IFOM reference line"
description: "Fictional straddle-type line, 6.5 km, stations A-D, depot at A, turnback beyond D"

main_track: {id: MAIN, length_m: 6500}
line_speed_limit_kmh: 80

stations:
  - {id: A, name: "Airport",    stopping_point_m: 200,  platform_length_m: 40, dwell_s: 30}
  - {id: B, name: "Bridge",     stopping_point_m: 1800, platform_length_m: 40, dwell_s: 30}
  - {id: C, name: "Central",    stopping_point_m: 3500, platform_length_m: 40, dwell_s: 30}
  - {id: D, name: "Docklands",  stopping_point_m: 5200, platform_length_m: 40, dwell_s: 30}

# Superelevation is the beam's cross tilt toward the inside of the curve; curvature
# and tilt ramp linearly over transition_m at both ends.
curves:
  - {start_m: 450,  end_m: 700,  radius_m: 300, superelevation_rad: 0.08, transition_m: 40, direction: left}
  - {start_m: 900,  end_m: 1100, radius_m: 150, superelevation_rad: 0.10, transition_m: 30, direction: right}
  - {start_m: 1250, end_m: 1550, radius_m: 500, superelevation_rad: 0.06, transition_m: 50, direction: left}
  - {start_m: 2400, end_m: 2650, radius_m: 200, superelevation_rad: 0.10, transition_m: 40, direction: right}
  - {start_m: 4000, end_m: 4400, radius_m: 800, superelevation_rad: 0.04, transition_m: 60, direction: left}

# Level where no gradient is listed. Straddle lines allow up to about 60 per mille.
gradients:
  - {start_m: 300,  end_m: 700,  slope_permille: 30}
  - {start_m: 1000, end_m: 1400, slope_permille: -25}
  - {start_m: 1400, end_m: 1700, slope_permille: 10}
  - {start_m: 2200, end_m: 2800, slope_permille: 40}
  - {start_m: 3800, end_m: 4400, slope_permille: -35}
  - {start_m: 4600, end_m: 5000, slope_permille: 20}

# Every change of grade (also to and from level track) has a parabolic vertical curve:
# the grade varies linearly over R |dS| centred on the change point (here 30 m to
# 120 m long). Estimate: R = 3000 m, cf. GB 50157-2013 (Code for design of metro,
# section on the vertical alignment): at least 5000 m (3000 m in difficult conditions)
# on main-line sections, 3000 m (2000 m) at station ends. The straddle monorail code
# (GB 50458) has its own values, not checked here; 3000 m sits in the range the brief
# gives for urban rail (2000-5000 m). Every stretch of constant grade between two
# vertical curves is longer than the 50 m GB 50157 asks for.
vertical_curve_radius_m: 3000

tunnels:
  - {id: T1, start_m: 2900, end_m: 3300}

# Curve limits keep the uncompensated lateral acceleration v^2/R - g tan(theta) near
# or below 0.5 m/s^2; switch zones are limited to 40 km/h.
speed_limits:
  - {start_m: 50,   end_m: 140,  limit_kmh: 40, reason: "switch S1 (depot)"}
  - {start_m: 450,  end_m: 700,  limit_kmh: 70, reason: "curve R 300 m"}
  - {start_m: 900,  end_m: 1100, limit_kmh: 50, reason: "curve R 150 m"}
  - {start_m: 2400, end_m: 2650, limit_kmh: 60, reason: "curve R 200 m"}
  - {start_m: 5390, end_m: 5480, limit_kmh: 40, reason: "switch S2 (turnback)"}

# Throw time (normal <-> reverse) of a straddle-type beam switch, which moves a whole
# beam segment: estimate 15 s. Published figures for joint-type and pivot beam switches
# of straddle monorails are of the order of 10-20 s per throw; no manufacturer's data
# sheet was checked for this value.
switches:
  - {id: S1, position_m: 80,   length_m: 30, reverse_track: DEPOT,    initially_reverse: false,
     throw_time_s: {value: 15, source: "estimate: straddle-type beam switch throw, 10-20 s class"}}
  - {id: S2, position_m: 5420, length_m: 30, reverse_track: TURNBACK, initially_reverse: false,
     throw_time_s: {value: 15, source: "estimate: straddle-type beam switch throw, 10-20 s class"}}

side_tracks:
  - {id: DEPOT,    kind: depot,    length_m: 300, via_switch: S1}
  - {id: TURNBACK, kind: turnback, length_m: 250, via_switch: S2}

# Occupancy sections (blocks): contiguous, covering every track; the switches lie in
# sections of their own (MAIN-01 and MAIN-15).
sections:
  - {id: MAIN-01, track: MAIN, start_m: 0,    end_m: 150}
  - {id: MAIN-02, track: MAIN, start_m: 150,  end_m: 500}
  - {id: MAIN-03, track: MAIN, start_m: 500,  end_m: 900}
  - {id: MAIN-04, track: MAIN, start_m: 900,  end_m: 1300}
  - {id: MAIN-05, track: MAIN, start_m: 1300, end_m: 1700}
  - {id: MAIN-06, track: MAIN, start_m: 1700, end_m: 2100}
  - {id: MAIN-07, track: MAIN, start_m: 2100, end_m: 2500}
  - {id: MAIN-08, track: MAIN, start_m: 2500, end_m: 2900}
  - {id: MAIN-09, track: MAIN, start_m: 2900, end_m: 3300}
  - {id: MAIN-10, track: MAIN, start_m: 3300, end_m: 3700}
  - {id: MAIN-11, track: MAIN, start_m: 3700, end_m: 4100}
  - {id: MAIN-12, track: MAIN, start_m: 4100, end_m: 4500}
  - {id: MAIN-13, track: MAIN, start_m: 4500, end_m: 4900}
  - {id: MAIN-14, track: MAIN, start_m: 4900, end_m: 5350}
  - {id: MAIN-15, track: MAIN, start_m: 5350, end_m: 5500}
  - {id: MAIN-16, track: MAIN, start_m: 5500, end_m: 6000}
  - {id: MAIN-17, track: MAIN, start_m: 6000, end_m: 6500}
  - {id: DEPOT-1,    track: DEPOT,    start_m: 0, end_m: 300}
  - {id: TURNBACK-1, track: TURNBACK, start_m: 0, end_m: 250}

# Routes the OC sets and locks for one vehicle (oc/README.md, docs/configuration.md).
# Every switch a journey passes needs a route, the straight path too. A route begins
# at its switch (entry_m) and is passed when the vehicle's rear is clear of the
# switch's section (exit_m on to_track); a route onto a side track changes track where
# the switch ends (leave_m on MAIN) at the side track's chainage 0 (join_m).
interlocking_cycle_s: {value: 0.2, source: "estimate: computer-based interlockings run a fixed input-process-output cycle of about 100-200 ms (issue 11); the slower end: the OC runs every 0.2 s of simulated time and what it decides (switches, route answers, movement authorities) holds from its next cycle, 0.2 s later (docs/design.md, Time); a vehicle at 80 km/h runs 4.4 m in a cycle, within authority_margin_m"}
authority_margin_m: {value: 5, source: "estimate: a movement authority ends 5 m before the switch (or the track's end), several times the VOBC's stopping accuracy (well under 1 m at stations)"}
routes:
  - {id: S1-MAIN, from_track: MAIN, to_track: MAIN, entry_m: 80, exit_m: 150,
     switches: [{id: S1, position: normal}], sections: [MAIN-01]}
  - {id: S1-DEPOT, from_track: MAIN, to_track: DEPOT, entry_m: 80, leave_m: 110, join_m: 0, exit_m: 0,
     switches: [{id: S1, position: reverse}], sections: [MAIN-01]}
  - {id: S2-MAIN, from_track: MAIN, to_track: MAIN, entry_m: 5420, exit_m: 5500,
     switches: [{id: S2, position: normal}], sections: [MAIN-15]}
  - {id: S2-TURNBACK, from_track: MAIN, to_track: TURNBACK, entry_m: 5420, leave_m: 5450, join_m: 0, exit_m: 0,
     switches: [{id: S2, position: reverse}], sections: [MAIN-15]}

# The running surface of the beam top under the two running-wheel lines (docs/
# equations.md, "Running surface"). The paper (Section 6.1) models it as ISO 8608
# grade A after laser scanning and vehicle tests [10-11]; it gives no coherence between
# the lines. Two lines 0.46 m apart on one beam are nearly coherent at the long
# wavelengths that carry most of the variance.
running_surface:
  description: "ISO 8608 class A on both wheel lines, isotropic-surface coherence"
  iso8608_class: {value: A, source: "paper Section 6.1: the running surface is similar to grade A of ISO 8608:2016 (printed 'ISO 8606')"}
  psd_at_n0_m3: {value: 16.0e-6, source: "ISO 8608:2016 Table 1: class A, geometric mean G_d(n0) = 16e-6 m^3 at n0 = 0.1 cycle/m (upper limit 32e-6), w = 2"}
  n_min_cpm: {value: 0.011, source: "ISO 8608:2016: the classification band 0.011-2.83 cycle/m (wavelengths 91 m to 0.35 m)"}
  n_max_cpm: {value: 2.83, source: "ISO 8608:2016: the classification band 0.011-2.83 cycle/m"}
  harmonics: {value: 512, source: "numerical choice: 64 log-spaced cosines per octave over the 8 octaves of the band (roughness.hpp)"}
  wheel_line_spacing_m: {value: 0.46, source: "the running tyres' centres on the beam top: 2 x running_tyre_half_spacing_m (0.23 m) of data/vehicles/straddle_short.yaml; the loader checks every vehicle against it"}
  coherence: {value: isotropic, source: "isotropic surface (Dodds and Robson 1973, J. Sound Vib. 31(2) 175-183; Kamash and Robson 1978, J. Sound Vib. 57(1) 89-100): for the ISO 8608 track PSD with w = 2 the coherency of two tracks b apart is x K1(x), x = 2 pi n b (derived in docs/equations.md); a cast concrete beam top is taken as isotropic, not measured"}
