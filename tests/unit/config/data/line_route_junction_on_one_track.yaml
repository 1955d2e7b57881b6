# Bad fixture: a junction on a route that stays on one track
id: small_line
main_track: {id: MAIN, length_m: 1000}
line_speed_limit_kmh: 80
stations:
  - {id: A, stopping_point_m: 100, platform_length_m: 40, dwell_s: 30}
  - {id: B, stopping_point_m: 700, platform_length_m: 40, dwell_s: 30}
vertical_curve_radius_m: 3000
switches:
  - {id: S1, position_m: 800, length_m: 30, reverse_track: TB, throw_time_s: {value: 15, source: "test value"}}
side_tracks:
  - {id: TB, kind: turnback, length_m: 200, via_switch: S1}
sections:
  - {id: M1, track: MAIN, start_m: 0, end_m: 500}
  - {id: M2, track: MAIN, start_m: 500, end_m: 1000}
  - {id: TB1, track: TB, start_m: 0, end_m: 200}
authority_margin_m: {value: 5, source: "test value"}
routes:
  - {id: S1-MAIN, from_track: MAIN, to_track: MAIN, entry_m: 800, exit_m: 1000, join_m: 0,
     switches: [{id: S1, position: normal}], sections: [M2]}
  - {id: S1-TB, from_track: MAIN, to_track: TB, entry_m: 800, leave_m: 830, join_m: 0, exit_m: 0,
     switches: [{id: S1, position: reverse}], sections: [M2, TB1]}

running_surface:
  iso8608_class: {value: A, source: "test fixture"}
  psd_at_n0_m3: {value: 16.0e-6, source: "test fixture: ISO 8608 class A"}
  n_min_cpm: {value: 0.011, source: "test fixture"}
  n_max_cpm: {value: 2.83, source: "test fixture"}
  harmonics: {value: 512, source: "test fixture"}
  wheel_line_spacing_m: {value: 0.46, source: "test fixture: the reference vehicle's running tyres"}
  coherence: {value: isotropic, source: "test fixture"}
