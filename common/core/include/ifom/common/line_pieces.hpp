// The pieces of a two-track line's circuit (layout: two_track, docs/configuration.md):
// which piece a main track chainage lies on and the physical chainage there. Pure, no
// I/O; defined in line_geometry.cpp (the expansion and station_direction in
// line_two_track.cpp).
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>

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

// Whether the line's main track is a circuit (a two-track line: it has pieces): its
// chainage wraps at length_m, p_m + n length_m (n whole) being the place p_m.
bool is_circuit(const config::Line &line);
// The chainage in [0, length_m) of the place p_m on a circuit; p_m itself on a line
// that is not one [m].
double circuit_chainage_m(const config::Line &line, double p_m);
// How far to_m lies ahead of from_m in the running direction: to_m - from_m on a line
// that is not a circuit; on a circuit that difference taken modulo length_m into
// [-behind_m, length_m - behind_m): a place up to behind_m behind from_m is behind it,
// any other ahead. The one rule by which every consumer differences two positions
// (docs/design.md, "Lines and tracks") [m]. Without behind_m: half a lap (another
// vehicle is ahead or behind, whichever is nearer).
double distance_ahead_m(const config::Line &line, double from_m, double to_m, double behind_m);
double distance_ahead_m(const config::Line &line, double from_m, double to_m);
// A point a vehicle drives to (its stopping point, the end of its movement authority)
// lies ahead of its front unless it is at most this far behind (overrun): on a circuit
// a point farther behind is the one on the next lap [m].
inline constexpr double kOverrunAllowance_m = 50.0;
// The running chainage (on a circuit: p + n length_m, n whole, running on across the
// wrap) of the place p_m as seen from reference_m, a running chainage: reference_m +
// distance_ahead_m(reference_m, p_m, behind_m) on a circuit, p_m itself elsewhere [m].
double running_chainage_near_m(const config::Line &line, double reference_m, double p_m,
                               double behind_m);
double running_chainage_near_m(const config::Line &line, double reference_m, double p_m);
// The running chainage of a front at position_m after lap wraps (VehicleState):
// position_m + lap x length_m on a circuit, position_m elsewhere [m].
double running_chainage_m(const config::Line &line, double position_m, std::uint32_t lap);
// Whether a vehicle on [rear_m, front_m] of a track overlaps the stretch [start_m,
// end_m] of it (open ends: touching is no overlap). On a circuit the rear may lie behind
// chainage 0 (the front just across the wrap): that part lies at the circuit's end.
bool extent_overlaps(const config::Line &line, double rear_m, double front_m, double start_m,
                     double end_m);

} // namespace ifom
