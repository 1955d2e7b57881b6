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
//   Parked vehicles on a depot track beside the main track count with the same chainage
//   (they come out through its exit switch; the ATS's route planner asks for the route).
// - withdraw k: k times, the rear member of the largest formation (a single vehicle if
//   no formation is left, the rearmost first) leaves: SVOM, marked to park, to the
//   stabling point it can reach (line.stabling_points: the first depot track whose
//   junction lies ahead, its free point furthest in, beyond the comfortable stopping
//   distance; leavers of one decision take the points in the order they run), or on a
//   line without stabling points to the next station it can stop at comfortably; the
//   formation shrinks (to a single vehicle in SVOM when one member is left). Of equal
//   formations the one whose rear can reach a stabling point goes first.
// - With a direction, only units running that way (journey_direction) take part.
// - park: a vehicle marked to park that stands still is parked (INACTIVE); one heading
//   for a stabling point only there (within kParkCapture_m of it).
// Every changed order has a new revision, issued_step and effective_step; orders that
// do not change are not repeated.
#pragma once

#include "ifom/ats/mode_decision.hpp"
#include "ifom/ats/supervision.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::ats {

// What the ATS knows of a vehicle at the judgment step (from its VehicleState).
struct VehicleView {
  double front_m{};     // [m]
  double speed_mps{};   // [m/s]
  double length_m{};    // [m]
  std::string track_id; // empty: the main track
};

// The direction a vehicle's journey runs: on a line with track pieces (two tracks) the
// direction of the piece its destination lies on; else up when the destination lies
// beyond the vehicle's start, down otherwise (and up without a destination).
Direction journey_direction(const config::Scenario &scenario, const OperationOrder &order);

// The stopping point of a destination: a station's or a stabling point's; none if unknown.
std::optional<double> destination_stopping_point_m(const config::Line &line,
                                                   const std::string &destination);

// Sizes, places, the vehicle ahead and the leader's rear of a formation's members from
// their order (front to back; one member left runs alone in SVOM); each is added to
// `touched` once.
void renumber(const std::string &formation_id, const std::vector<OperationOrder *> &members,
              std::vector<OperationOrder *> &touched);

// The changed orders `touched` as issued: each a new revision, issued_step and
// effective_step (updated in place), returned in that order.
std::vector<OperationOrder> issue(const std::vector<OperationOrder *> &touched,
                                  std::uint32_t issued_step, std::uint32_t effective_step);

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
                        std::uint32_t issued_step, std::uint32_t effective_step,
                        std::optional<Direction> direction = std::nullopt) const;

  // Parks every vehicle marked to park that stands still (speed below standstill_mps).
  RegroupResult park(std::vector<OperationOrder> &orders,
                     const std::map<std::string, VehicleView> &vehicles, std::uint32_t issued_step,
                     std::uint32_t effective_step) const;

  // The stabling point a vehicle at `v` can still reach and stop at (the first depot
  // track whose junction lies ahead, its free point furthest in beyond the comfortable
  // stopping distance), not taken by a vehicle standing there or by an order heading
  // there; nullptr when none.
  const config::StablingPoint *
  reachable_stabling_point(const VehicleView &v, const std::vector<OperationOrder> &orders,
                           const std::map<std::string, VehicleView> &vehicles) const;

  // The vehicles heading for the stabling points of one depot track (the points their
  // orders name, whenever each was chosen) take those points in the order they will
  // arrive: the one with least still to go to the track's junction (on the depot track
  // already: the one furthest in) the point furthest in, so that none stops behind a
  // vehicle parked short of its own point. Each order whose point changes is issued
  // again (a new revision).
  RegroupResult order_stabling(std::vector<OperationOrder> &orders,
                               const std::map<std::string, VehicleView> &vehicles,
                               std::uint32_t issued_step, std::uint32_t effective_step) const;

  static constexpr double kParkCapture_m = 5.0; // [m]

private:
  bool add_one(std::vector<OperationOrder> &orders,
               const std::map<std::string, VehicleView> &vehicles, RegroupResult &result,
               std::vector<OperationOrder *> &touched, std::optional<Direction> direction) const;
  bool withdraw_one(std::vector<OperationOrder> &orders,
                    const std::map<std::string, VehicleView> &vehicles, RegroupResult &result,
                    std::vector<OperationOrder *> &touched, std::optional<Direction> direction,
                    std::vector<OperationOrder *> &leavers,
                    std::vector<std::string> &left_formations) const;
  // order_stabling() on `touched` (not issued), with a note per order changed.
  void order_stabling(std::vector<OperationOrder> &orders,
                      const std::map<std::string, VehicleView> &vehicles,
                      std::vector<OperationOrder *> &touched,
                      std::vector<std::string> &notes) const;

  const config::Scenario &scenario_;
  LineGeometry line_;
  double deceleration_mps2_;
  double margin_m_;
};

} // namespace ifom::ats
