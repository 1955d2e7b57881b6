// ATS core: the operation orders of the vehicles and the train describer. Pure: plain
// values in, plain values out, no DDS.
#pragma once

#include "ifom/common/config.hpp"
#include "ifom/common/constants.hpp"
#include "ifom/common/line_geometry.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ifom::ats {

enum class Mode { inactive, svom, ifom };

// What the ATS orders one vehicle to do (published as OperationCommand).
struct OperationOrder {
  std::string vehicle_id;
  std::uint32_t revision{1};
  std::uint32_t issued_step{0};
  std::uint32_t effective_step{0};
  Mode mode{Mode::svom};
  config::DrivingProfile profile{config::DrivingProfile::ato};
  std::string formation_id; // empty in SVOM
  std::uint8_t position_in_formation{0};
  std::uint8_t formation_size{1};
  std::string vehicle_ahead_id;   // empty for a leader or single vehicle
  std::string formation_rear_id;  // the formation's last member, for its leader; else empty
  double standstill_distance_m{}; // d_stop [m]
  double time_gap_s{};            // t_s [s]
  std::string destination_station;
  double departure_time_s{}; // [s]
  // The passengers' load from effective_step on (the ATS's passenger model at a stop,
  // OperationCommand.mass_kg = empty mass + this); none: the scenario's load_kg [kg]
  std::optional<double> load_kg;
  bool park_when_stopped{
      false};         // ATS-internal (not in the command): withdrawn, parks when it stands
  bool failed{false}; // ATS-internal: its VOBC failed (failures.hpp), out of service for good
};

// The orders in force at the start of the run: every member of a scenario formation
// in IFOM (its place, the member ahead, for the leader the rear member; the leader's
// profile, destination and departure), every other vehicle in SVOM, driving its
// profile to its destination (the regrouping changes them later, regrouping.hpp).
std::vector<OperationOrder> initial_orders(const config::Scenario &scenario);

// A departure or an arrival seen in the vehicles' states.
struct DescriberEvent {
  enum class Kind { departure, arrival };
  Kind kind;
  std::string vehicle_id;
  std::string station_id;
  std::uint32_t step;
  double stopping_error_m; // arrival: front minus stopping point [m]; departure: 0
};

// Follows each vehicle's position and speed and reports when it leaves a station or
// comes to a stop at one.
class TrainDescriber {
public:
  TrainDescriber(const config::Line &line, double platform_capture_m = kPlatformCapture_m);

  std::vector<DescriberEvent> update(const std::string &vehicle_id, std::uint32_t step,
                                     double front_m, double speed_mps);

  static constexpr double kPlatformCapture_m =
      5.0; // a stop this close to a stopping point is an arrival [m]

private:
  struct Track {
    bool standing{true};
    std::string at_station; // station it stands at, empty elsewhere
  };
  const config::Station *station_near(double front_m) const;

  LineGeometry geometry_;
  double capture_m_;
  std::map<std::string, Track> tracks_;
};

} // namespace ifom::ats
