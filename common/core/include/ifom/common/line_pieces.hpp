// The pieces of a two-track line's circuit (layout: two_track, docs/configuration.md):
// which piece a main track chainage lies on and the physical chainage there. Pure, no
// I/O; defined in line_geometry.cpp.
#pragma once

#include "ifom/common/config.hpp"

namespace ifom {

// The piece of a two-track line's circuit (line.pieces) at main track chainage p_m:
// the one with start_m <= p_m < end_m, the last one also at its end_m; nullptr when
// the line has no pieces or p_m lies outside [0, line.length_m].
const config::TrackPiece *piece_at(const config::Line &line, double p_m);
// Physical chainage at circuit chainage p_m: on UP x = p_m; on DOWN the UP track's
// chainage of the place opposite, x = DOWN.end_m - p_m (2L + T - p); in a turning loop
// the distance from the loop's start, p_m - start_m. p_m itself when piece_at gives
// nullptr (no pieces: one-track lines) [m].
double physical_chainage_m(const config::Line &line, double p_m);

} // namespace ifom
