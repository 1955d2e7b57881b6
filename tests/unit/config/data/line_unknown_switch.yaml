# Bad fixture: side track via an unknown switch
id: small_line
main_track: {id: MAIN, length_m: 1000}
line_speed_limit_kmh: 80
stations:
  - {id: A, stopping_point_m: 100, platform_length_m: 40, dwell_s: 30}
  - {id: B, stopping_point_m: 900, platform_length_m: 40, dwell_s: 30}
curves:
  - {start_m: 200, end_m: 400, radius_m: 300, superelevation_rad: 0.08, transition_m: 40, direction: left}
  - {start_m: 500, end_m: 700, radius_m: 150, superelevation_rad: 0.10, transition_m: 30, direction: right}
gradients:
  - {start_m: 100, end_m: 300, slope_permille: 30}
  - {start_m: 300, end_m: 600, slope_permille: -25}
vertical_curve_radius_m: 3000
tunnels:
  - {id: T1, start_m: 600, end_m: 800}
speed_limits:
  - {start_m: 500, end_m: 700, limit_kmh: 50}
switches:
  - {id: S1, position_m: 950, length_m: 30, reverse_track: TB}
side_tracks:
  - {id: TB, kind: turnback, length_m: 200, via_switch: S9}
sections:
  - {id: M1, track: MAIN, start_m: 0, end_m: 500}
  - {id: M2, track: MAIN, start_m: 500, end_m: 1000}
  - {id: TB1, track: TB, start_m: 0, end_m: 200}

running_surface:
  iso8608_class: {value: A, source: "test fixture"}
  psd_at_n0_m3: {value: 16.0e-6, source: "test fixture: ISO 8608 class A"}
  n_min_cpm: {value: 0.011, source: "test fixture"}
  n_max_cpm: {value: 2.83, source: "test fixture"}
  harmonics: {value: 512, source: "test fixture"}
  wheel_line_spacing_m: {value: 0.46, source: "test fixture: the reference vehicle's running tyres"}
  coherence: {value: isotropic, source: "test fixture"}
