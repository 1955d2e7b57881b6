// Which track a vehicle runs on: the front follows the switches as they lie. Pure, no
// I/O. The plant uses it every step (vehicle_plant/README.md, "Track").
//
// A vehicle on track T whose front crosses the entry of a switch area (the entry_m of
// the routes from T there) takes the route whose switches all lie as it needs them: at
// that route's leave_m the front changes to its to_track (on a through route it stays on
// T). Tracks side by side share the chainage, so a change of track never moves the
// front: a route whose join_m differs from its leave_m cannot be followed (fault). Faults
// (the vehicle would derail on a real line): a switch still moving as the front crosses
// the entry, or no route there whose switches all lie right (a switch set against it).
// On a fault the vehicle stays on its track.
#pragma once

#include "ifom/common/config.hpp"

#include <map>
#include <string>

namespace ifom {

enum class SwitchLie { normal, reverse, moving };

struct TrackMove {
  std::string track_id; // track of the front after the move
  std::string fault;    // empty: none; else what went wrong, for an error event
};

// The front moved from prev_front_m to front_m (>= prev_front_m) on track_id; `lies` holds
// the position of every switch (a switch not in it counts as normal). Crossings are
// handled in chainage order; at most one change of track per route.
TrackMove follow_track(const config::Line &line, const std::string &track_id, double prev_front_m,
                       double front_m, const std::map<std::string, SwitchLie> &lies);

} // namespace ifom
