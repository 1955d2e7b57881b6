// The pieces of a two-track line's circuit (layout: two_track, docs/configuration.md):
// which piece a main track chainage lies on and the physical chainage there. Pure, no
// I/O; defined in line_geometry.cpp (the expansion and station_direction in
// line_two_track.cpp).
#pragma once

#include "ifom/common/config.hpp"

namespace ifom {

namespace config {
// The turning loops of a two-track line (its file's turning_loops): each one left-hand
// curve over its whole length, level, with one speed limit.
struct TurningLoops {
  double length_m{};           // T [m]
  double radius_m{};           // [m]
  double superelevation_rad{}; // [rad]
  double transition_m{};       // each end, at most length_m / 2 [m]
  double limit_mps{};          // [m/s]
};
} // namespace config

// The circuit of a two-track line from its UP track's items (docs/configuration.md,
// "Two-track lines"): UP [0, L], LOOP-D [L, L+T], DOWN [L+T, 2L+T] with x = 2L+T - p,
// LOOP-A [2L+T, 2L+2T]. line holds the UP track (length_m = L, stations, curves,
// gradients, tunnels, speed limits in x); afterwards it holds the circuit: stations
// S-up and S-down, mirrored curves (turning the other way), gradients (sign changed),
// tunnels T-up and T-down and limits, the loops' curves and limits, the pieces, and
// length_m = 2L + 2T (also the main track's). Validation is the loader's.
void expand_two_track(config::Line &line, const config::TurningLoops &loops);

// The piece of a two-track line's circuit (line.pieces) at main track chainage p_m:
// the one with start_m <= p_m < end_m, the last one also at its end_m; nullptr when
// the line has no pieces or p_m lies outside [0, line.length_m].
const config::TrackPiece *piece_at(const config::Line &line, double p_m);
// Physical chainage at circuit chainage p_m: on UP x = p_m; on DOWN the UP track's
// chainage of the place opposite, x = DOWN.end_m - p_m (2L + T - p); in a turning loop
// the distance from the loop's start, p_m - start_m. p_m itself when piece_at gives
// nullptr (no pieces: one-track lines) [m].
double physical_chainage_m(const config::Line &line, double p_m);
// The running direction of a station: -1 on a two-track line's DOWN piece, +1 everywhere
// else (UP, and every station of a line without pieces) [-].
int station_direction(const config::Line &line, const config::Station &station);

} // namespace ifom
