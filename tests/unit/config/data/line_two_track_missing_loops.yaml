# Bad fixture: layout two_track without turning_loops
# Circuit: UP [0, 1000], LOOP-D [1000, 1200], DOWN [1200, 2200], LOOP-A [2200, 2400].
id: small_two_track
layout: two_track
main_track: {id: MAIN, length_m: 1000}
line_speed_limit_kmh: 80
stations:
  - {id: A, stopping_point_m: 100, platform_length_m: 40, dwell_s: 30}
  - {id: B, name: "Bridge", stopping_point_m: 900, platform_length_m: 40, dwell_s: 20}
curves:
  - {start_m: 200, end_m: 400, radius_m: 300, superelevation_rad: 0.08, transition_m: 40, direction: left}
gradients:
  - {start_m: 300, end_m: 600, slope_permille: 20}
vertical_curve_radius_m: 3000
tunnels:
  - {id: T1, start_m: 600, end_m: 800}
speed_limits:
  - {start_m: 200, end_m: 400, limit_kmh: 70, reason: "curve"}
circuit_speed_limits:
  - {start_m: 490, end_m: 530, limit_kmh: 40}
  - {start_m: 1750, end_m: 1850, limit_kmh: 40, reason: "overlaps the mirrored curve limit [1800, 2000]"}
switches:
  - {id: W1, position_m: 500, length_m: 20, reverse_track: DEPOT}
  - {id: W2, position_m: 800, length_m: 20, reverse_track: DEPOT}
side_tracks:
  - {id: DEPOT, kind: depot, start_m: 520, length_m: 280, via_switch: W1}
sections:
  - {id: M1, track: MAIN, start_m: 0, end_m: 500}
  - {id: M2, track: MAIN, start_m: 500, end_m: 520}
  - {id: M3, track: MAIN, start_m: 520, end_m: 800}
  - {id: M4, track: MAIN, start_m: 800, end_m: 820}
  - {id: M5, track: MAIN, start_m: 820, end_m: 2400}
  - {id: DEPOT-1, track: DEPOT, start_m: 520, end_m: 800}
stabling_points:
  - {id: S1, track: DEPOT, stopping_point_m: 790}
  - {id: S2, track: DEPOT, stopping_point_m: 780}

running_surface:
  iso8608_class: {value: A, source: "test fixture"}
  psd_at_n0_m3: {value: 16.0e-6, source: "test fixture: ISO 8608 class A"}
  n_min_cpm: {value: 0.011, source: "test fixture"}
  n_max_cpm: {value: 2.83, source: "test fixture"}
  harmonics: {value: 512, source: "test fixture"}
  wheel_line_spacing_m: {value: 0.46, source: "test fixture: the reference vehicle's running tyres"}
  coherence: {value: isotropic, source: "test fixture"}
