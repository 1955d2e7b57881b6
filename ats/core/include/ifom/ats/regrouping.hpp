// How the ATS carries out a mode decision on the fleet it supervises: which vehicles
// join which formation, which member leaves, and the new operation orders that say so.
// Pure core (no DDS).
//
// Rules (ats/README.md "Regrouping"):
// - add k: k times, of the parked (INACTIVE) vehicles, the one with the smallest gap to
//   the in-service unit ahead of it (a formation, or a single vehicle, with fewer than
//   max_formation_size members) joins that unit as its new rear member: it follows the
//   unit's rear in IFOM and takes the leader's destination; the leader (a single vehicle
//   becomes the leader of a new formation "F-<its id>") and every member get the new
//   size, the leader the new rear.
// - withdraw k: k times, the rear member of the largest formation (a single vehicle if
//   no formation is left, the rearmost first) leaves: SVOM to the next station it can
//   stop at comfortably, marked to park; the formation shrinks (to a single vehicle in
//   SVOM when one member is left).
// - park: a vehicle marked to park that stands still is parked (INACTIVE).
// Every changed order has a new revision, issued_step and effective_step; orders that
// do not change are not repeated.
#pragma once

#include "ifom/ats/supervision.hpp"

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace ifom::ats {

// What the ATS knows of a vehicle at the judgment step (from its VehicleState).
struct VehicleView {
  double front_m{};   // [m]
  double speed_mps{}; // [m/s]
  double length_m{};  // [m]
};

struct RegroupResult {
  std::vector<OperationOrder> changed; // new orders (also applied to `orders`)
  int done{};                          // vehicles added (+) or withdrawn (-) [-]
  std::vector<std::string> notes;      // what was done, or why not, one per vehicle
};

class Regrouper {
public:
  // comfortable_deceleration_mps2: used to find the station a leaving member can still
  // stop at (its stopping distance v^2 / 2b plus margin_m) [m/s^2], [m].
  Regrouper(const config::Scenario &scenario, double comfortable_deceleration_mps2,
            double margin_m);

  // Carries out `change` vehicles (+ add, - withdraw) on `orders` (updated in place).
  RegroupResult regroup(int change, std::vector<OperationOrder> &orders,
                        const std::map<std::string, VehicleView> &vehicles,
                        std::uint32_t issued_step, std::uint32_t effective_step) const;

  // Parks every vehicle marked to park that stands still (speed below standstill_mps).
  RegroupResult park(std::vector<OperationOrder> &orders,
                     const std::map<std::string, VehicleView> &vehicles, std::uint32_t issued_step,
                     std::uint32_t effective_step) const;

  static constexpr double kStandstill_mps = 0.01; // [m/s]

private:
  bool add_one(std::vector<OperationOrder> &orders,
               const std::map<std::string, VehicleView> &vehicles, RegroupResult &result,
               std::vector<OperationOrder *> &touched) const;
  bool withdraw_one(std::vector<OperationOrder> &orders,
                    const std::map<std::string, VehicleView> &vehicles, RegroupResult &result,
                    std::vector<OperationOrder *> &touched) const;

  const config::Scenario &scenario_;
  LineGeometry line_;
  double deceleration_mps2_;
  double margin_m_;
};

} // namespace ifom::ats
