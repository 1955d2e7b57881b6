// How the ATS takes a failed vehicle out of service (docs/design.md, "Faults"). Pure core
// (no DDS).
//
// A vehicle is failed when its plant says it lost its VOBC's commands
// (VehicleState.commands_lost, set from the first step without a command: the plant's
// fail-safe rule holds, the vehicle brakes to a stop and stays there). The ATS sees it in
// the states of its cycle step A (the plants write the flag in the state sample itself,
// so A does not depend on when a notice arrived) and, before it judges the capacity at A:
// - the failed vehicle's order becomes INACTIVE and failed: it leaves the capacity (Kc
//   counts the vehicles in service) for good and is never regrouped (a parked vehicle is
//   added into a formation, a failed one is not);
// - its formation is cut at it, as a split: the members ahead stay the formation (one
//   left runs alone in SVOM); each member behind runs alone in SVOM to the formation's
//   destination, keeping single-vehicle spacing to the vehicle ahead of it (the failed
//   one for the first; vobc: "Single-vehicle spacing"): on one track it cannot pass the
//   failed vehicle, so it stops behind it, as its protection made it do already. They
//   stay in service (counted in Kc).
// The orders take effect like every order of A: at A + the command lead.
#pragma once

#include "ifom/ats/supervision.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ifom::ats {

struct FailureResult {
  std::vector<OperationOrder> changed; // new orders (also applied to `orders`), in order
  std::vector<std::string> notes;      // what was done, one line per vehicle
};

// Takes `failed_id` out of service in `orders` (updated in place); nothing when its order
// is failed already or unknown. Every changed order gets a new revision, `issued_step`
// and `effective_step`.
FailureResult take_out_failed(const std::string &failed_id, std::vector<OperationOrder> &orders,
                              std::uint32_t issued_step, std::uint32_t effective_step);

} // namespace ifom::ats
