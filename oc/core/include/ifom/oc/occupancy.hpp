// OC core: section and switch occupancy from the vehicles' extents, and the switch
// positions the OC holds. Pure: plain values in, plain values out, no DDS.
#pragma once

#include "ifom/common/config.hpp"

#include <string>
#include <vector>

namespace ifom::oc {

// The stretch of track one vehicle covers.
struct VehicleExtent {
  std::string vehicle_id;
  std::string track_id;
  double rear_m{};  // [m]
  double front_m{}; // [m]
};

struct SectionStatus {
  std::string section_id;
  std::string track_id;
  double start_m{};
  double end_m{};
  bool occupied{false};
  std::vector<std::string> vehicles; // in the order of the extents given
};

struct SwitchStatus {
  std::string switch_id;
  bool reverse{false};
  bool locked{false};
  std::string locked_for_route;
  bool occupied{false};
};

class Occupancy {
public:
  explicit Occupancy(const config::Line &line);

  // Recomputes occupancy from all vehicles' extents of one step. Returns what changed
  // since the previous call (everything on the first call).
  struct Changes {
    std::vector<SectionStatus> sections;
    std::vector<SwitchStatus> switches;
  };
  Changes update(const std::vector<VehicleExtent> &extents);

  const std::vector<SectionStatus> &sections() const { return sections_; }
  const std::vector<SwitchStatus> &switches() const { return switches_; }

private:
  config::Line line_;
  std::vector<SectionStatus> sections_;
  std::vector<SwitchStatus> switches_;
  bool first_update_{true};
};

} // namespace ifom::oc
