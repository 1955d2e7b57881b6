# Two-track line for the IFOM simulator: a fictional 2.8 km straddle-type line with
# four stations, one track per direction and a turning loop at each terminal, and a
# depot track with six stabling points beside each track. Format and the circuit
# chainage: docs/configuration.md ("Two-track lines").
#
# layout: two_track. main_track.length_m is the UP track (running direction A -> D,
# chainage x from 0 at A's end); stations, curves, gradients, tunnels and speed_limits
# are given on the UP track in x and the loader mirrors them onto the DOWN track. The
# vehicles run on one circuit chainage p of the main track MAIN:
#   UP [0, 2800] (x = p), LOOP-D [2800, 3040], DOWN [3040, 5840] (x = 5840 - p),
#   LOOP-A [5840, 6080].
# circuit_speed_limits, switches, side_tracks, sections, routes and stabling_points are
# given directly in p (not mirrored).
id: two_track_line
name: "IFOM two-track line"
description: "Fictional straddle-type line, 2 x 2.8 km, stations A-D, turning loops at A and D, depot track beside each track"

layout: two_track
main_track: {id: MAIN, length_m: 2800}
line_speed_limit_kmh: 80

# Each station becomes <id>-up at p = stopping_point_m and <id>-down at
# p = 5840 - (stopping_point_m - platform_length_m) (the platform opposite):
# A-up 200, B-up 1000, C-up 1800, D-up 2600, D-down 3280, C-down 4080, B-down 4880,
# A-down 5680.
stations:
  - {id: A, name: "Airport",    stopping_point_m: 200,  platform_length_m: 40, dwell_s: 30}
  - {id: B, name: "Bridge",     stopping_point_m: 1000, platform_length_m: 40, dwell_s: 30}
  - {id: C, name: "Central",    stopping_point_m: 1800, platform_length_m: 40, dwell_s: 30}
  - {id: D, name: "Docklands",  stopping_point_m: 2600, platform_length_m: 40, dwell_s: 30}

# UP track. Superelevation is the beam's cross tilt toward the inside of the curve;
# curvature and tilt ramp linearly over transition_m at both ends. On DOWN each curve
# turns the other way (left <-> right). None lies within 100 m of the track's ends
# (the turning loops).
curves:
  - {start_m: 400,  end_m: 600,  radius_m: 300, superelevation_rad: 0.08, transition_m: 40, direction: left}
  - {start_m: 1550, end_m: 1700, radius_m: 200, superelevation_rad: 0.10, transition_m: 30, direction: right}
  - {start_m: 2000, end_m: 2300, radius_m: 500, superelevation_rad: 0.06, transition_m: 50, direction: left}

# UP track; level where no gradient is listed; on DOWN the sign flips (uphill A -> D
# is downhill D -> A). Straddle lines allow up to about 60 per mille. The UP track
# rises 17 m from A to D.
gradients:
  - {start_m: 300,  end_m: 700,  slope_permille: 30}
  - {start_m: 700,  end_m: 900,  slope_permille: -15}
  - {start_m: 1900, end_m: 2300, slope_permille: 20}

# Every change of grade has a parabolic vertical curve, R |dS| long centred on the
# change point (here 45 m to 135 m). Same estimate as the reference line: R = 3000 m,
# cf. GB 50157-2013 (Code for design of metro, vertical alignment): at least 5000 m
# (3000 m in difficult conditions) on main-line sections, 3000 m (2000 m) at station
# ends; urban rail uses about 2000-5000 m. The turning loops are level, so every
# vertical curve lies inside the UP track (first from 255 m, last to 2330 m).
vertical_curve_radius_m: 3000

# T1 becomes T1-up [2050, 2250] and T1-down [3590, 3790].
tunnels:
  - {id: T1, start_m: 2050, end_m: 2250}

# UP track, mirrored onto DOWN. Curve limits keep the uncompensated lateral
# acceleration v^2/R - g tan(theta) at or below about 0.5 m/s^2: R 300 m at 70 km/h
# 0.47 m/s^2, R 200 m at 55 km/h 0.18 m/s^2, R 500 m at the line speed 0.40 m/s^2.
speed_limits:
  - {start_m: 400,  end_m: 600,  limit_kmh: 70, reason: "curve R 300 m"}
  - {start_m: 1550, end_m: 1700, limit_kmh: 55, reason: "curve R 200 m"}

# Turning loops beyond D (LOOP-D) and beyond A (LOOP-A): 240 m each, one left-hand
# curve of R 40 m with 20 m transitions, level, 25 km/h. Estimate: a tight balloon loop
# of a small straddle system (straddle beams allow radii down to about 40-50 m in depot
# and terminal areas); at 25 km/h on 0.06 rad the uncompensated lateral acceleration is
# 0.62 m/s^2, a little above the 0.5 m/s^2 of the main-line curves, accepted at the
# low speed of a terminal loop without passengers' standing movements.
turning_loops: {length_m: 240, radius_m: 40, superelevation_rad: 0.06, transition_m: 20, limit_kmh: 25}

# Switch zones, in circuit chainage p (not mirrored): 40 km/h, 10 m before each switch
# to 10 m beyond it. W3 (x 1610-1640) lies in the mirror of the R 200 m curve on DOWN;
# where a circuit limit overlaps a mirrored one the lower applies.
circuit_speed_limits:
  - {start_m: 1090, end_m: 1140, limit_kmh: 40, reason: "switch W1 (UP to depot DEPOT-U)"}
  - {start_m: 1460, end_m: 1510, limit_kmh: 40, reason: "switch W2 (DEPOT-U to UP)"}
  - {start_m: 4190, end_m: 4240, limit_kmh: 40, reason: "switch W3 (DOWN to depot DEPOT-D)"}
  - {start_m: 4560, end_m: 4610, limit_kmh: 40, reason: "switch W4 (DEPOT-D to DOWN)"}

# Switches on the main track (circuit chainage p). Throw time (normal <-> reverse) of a
# straddle-type beam switch, which moves a whole beam segment: estimate 15 s. Published
# figures for joint-type and pivot beam switches of straddle monorails are of the order
# of 10-20 s per throw; no manufacturer's data sheet was checked for this value.
switches:
  - {id: W1, position_m: 1100, length_m: 30, reverse_track: DEPOT-U, initially_reverse: false,
     throw_time_s: {value: 15, source: "estimate: straddle-type beam switch throw, 10-20 s class"}}
  - {id: W2, position_m: 1470, length_m: 30, reverse_track: DEPOT-U, initially_reverse: false,
     throw_time_s: {value: 15, source: "estimate: straddle-type beam switch throw, 10-20 s class"}}
  - {id: W3, position_m: 4200, length_m: 30, reverse_track: DEPOT-D, initially_reverse: false,
     throw_time_s: {value: 15, source: "estimate: straddle-type beam switch throw, 10-20 s class"}}
  - {id: W4, position_m: 4570, length_m: 30, reverse_track: DEPOT-D, initially_reverse: false,
     throw_time_s: {value: 15, source: "estimate: straddle-type beam switch throw, 10-20 s class"}}

# Depot tracks beside the main track, in the main track's chainage alongside: a vehicle
# keeps its chainage when it changes track. Each is entered through its first switch
# (via_switch) and left through the second onto the main track.
side_tracks:
  - {id: DEPOT-U, kind: depot, start_m: 1130, length_m: 340, via_switch: W1}
  - {id: DEPOT-D, kind: depot, start_m: 4230, length_m: 340, via_switch: W3}

# Occupancy sections (blocks), in p: contiguous, covering every track; each switch in
# a section of its own, each turning loop one section.
sections:
  - {id: MAIN-01,     track: MAIN, start_m: 0,    end_m: 400}
  - {id: MAIN-02,     track: MAIN, start_m: 400,  end_m: 800}
  - {id: MAIN-03,     track: MAIN, start_m: 800,  end_m: 1100}
  - {id: MAIN-W1,     track: MAIN, start_m: 1100, end_m: 1130}
  - {id: MAIN-04,     track: MAIN, start_m: 1130, end_m: 1470}
  - {id: MAIN-W2,     track: MAIN, start_m: 1470, end_m: 1500}
  - {id: MAIN-05,     track: MAIN, start_m: 1500, end_m: 1900}
  - {id: MAIN-06,     track: MAIN, start_m: 1900, end_m: 2300}
  - {id: MAIN-07,     track: MAIN, start_m: 2300, end_m: 2800}
  - {id: MAIN-LOOP-D, track: MAIN, start_m: 2800, end_m: 3040}
  - {id: MAIN-08,     track: MAIN, start_m: 3040, end_m: 3400}
  - {id: MAIN-09,     track: MAIN, start_m: 3400, end_m: 3800}
  - {id: MAIN-10,     track: MAIN, start_m: 3800, end_m: 4200}
  - {id: MAIN-W3,     track: MAIN, start_m: 4200, end_m: 4230}
  - {id: MAIN-11,     track: MAIN, start_m: 4230, end_m: 4570}
  - {id: MAIN-W4,     track: MAIN, start_m: 4570, end_m: 4600}
  - {id: MAIN-12,     track: MAIN, start_m: 4600, end_m: 5000}
  - {id: MAIN-13,     track: MAIN, start_m: 5000, end_m: 5400}
  - {id: MAIN-14,     track: MAIN, start_m: 5400, end_m: 5840}
  - {id: MAIN-LOOP-A, track: MAIN, start_m: 5840, end_m: 6080}
  - {id: DEPOT-U-1,   track: DEPOT-U, start_m: 1130, end_m: 1470}
  - {id: DEPOT-D-1,   track: DEPOT-D, start_m: 4230, end_m: 4570}

# Routes the OC sets and locks for one vehicle (oc/README.md, docs/configuration.md).
# Every switch a journey passes needs a route, the straight path too. A route begins
# at its switch (entry_m) and is passed when the vehicle's rear is clear of the
# switch's section (exit_m on to_track). Into a depot track the front changes track
# where the entry switch ends (leave_m on MAIN = join_m on the depot track, its start);
# out of it at the depot track's end (leave_m), onto MAIN at the exit switch's start
# (join_m), the switch lying in [join_m, exit_m] on MAIN.
interlocking_cycle_s: {value: 0.2, source: "estimate: computer-based interlockings run a fixed input-process-output cycle of about 100-200 ms (issue 11); the slower end: the OC runs every 0.2 s of simulated time and what it decides (switches, route answers, movement authorities) holds from its next cycle, 0.2 s later (docs/design.md, Time); a vehicle at 80 km/h runs 4.4 m in a cycle, within authority_margin_m"}
authority_margin_m: {value: 5, source: "estimate: a movement authority ends 5 m before the switch (or the track's end), several times the VOBC's stopping accuracy (well under 1 m at stations)"}
routes:
  - {id: W1-UP, from_track: MAIN, to_track: MAIN, entry_m: 1100, exit_m: 1130,
     switches: [{id: W1, position: normal}], sections: [MAIN-W1]}
  - {id: W1-DEPOT-U, from_track: MAIN, to_track: DEPOT-U, entry_m: 1100, leave_m: 1130, join_m: 1130, exit_m: 1130,
     switches: [{id: W1, position: reverse}], sections: [MAIN-W1]}
  - {id: W2-UP, from_track: MAIN, to_track: MAIN, entry_m: 1470, exit_m: 1500,
     switches: [{id: W2, position: normal}], sections: [MAIN-W2]}
  - {id: W2-OUT, from_track: DEPOT-U, to_track: MAIN, entry_m: 1470, leave_m: 1470, join_m: 1470, exit_m: 1500,
     switches: [{id: W2, position: reverse}], sections: [MAIN-W2]}
  - {id: W3-DOWN, from_track: MAIN, to_track: MAIN, entry_m: 4200, exit_m: 4230,
     switches: [{id: W3, position: normal}], sections: [MAIN-W3]}
  - {id: W3-DEPOT-D, from_track: MAIN, to_track: DEPOT-D, entry_m: 4200, leave_m: 4230, join_m: 4230, exit_m: 4230,
     switches: [{id: W3, position: reverse}], sections: [MAIN-W3]}
  - {id: W4-DOWN, from_track: MAIN, to_track: MAIN, entry_m: 4570, exit_m: 4600,
     switches: [{id: W4, position: normal}], sections: [MAIN-W4]}
  - {id: W4-OUT, from_track: DEPOT-D, to_track: MAIN, entry_m: 4570, leave_m: 4570, join_m: 4570, exit_m: 4600,
     switches: [{id: W4, position: reverse}], sections: [MAIN-W4]}

# Where a vehicle parks, its front at stopping_point_m on a depot track (circuit
# chainage). 40 m apart: a 13.5 m vehicle (data/vehicles/straddle_short.yaml) plus
# more than 10 m clear to the next; the first 10 m short of the track's end (the
# movement authority ends authority_margin_m = 5 m before it, at W2's or W4's route).
# Six per depot track, one for every vehicle of the twelve of scenarios/morning_peak.yaml
# (six parked at the start, up to five more withdrawn as demand falls: with three per
# track none was free, and the morning's withdraw decisions could not be carried out).
# The sixth, U6 at 1260 m (D6 at 4360 m), lies 130 m past the entry switch's end at
# 1130 m (4230 m): a vehicle entering at the switch's 40 km/h (11.1 m/s) stops within
# 88 m at the stopping deceleration 0.7 m/s^2 (data/controllers/vobc_default.yaml).
stabling_points:
  - {id: U1, track: DEPOT-U, stopping_point_m: 1460}
  - {id: U2, track: DEPOT-U, stopping_point_m: 1420}
  - {id: U3, track: DEPOT-U, stopping_point_m: 1380}
  - {id: U4, track: DEPOT-U, stopping_point_m: 1340}
  - {id: U5, track: DEPOT-U, stopping_point_m: 1300}
  - {id: U6, track: DEPOT-U, stopping_point_m: 1260}
  - {id: D1, track: DEPOT-D, stopping_point_m: 4560}
  - {id: D2, track: DEPOT-D, stopping_point_m: 4520}
  - {id: D3, track: DEPOT-D, stopping_point_m: 4480}
  - {id: D4, track: DEPOT-D, stopping_point_m: 4440}
  - {id: D5, track: DEPOT-D, stopping_point_m: 4400}
  - {id: D6, track: DEPOT-D, stopping_point_m: 4360}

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
