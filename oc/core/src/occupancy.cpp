#include "ifom/oc/occupancy.hpp"

#include "ifom/common/line_pieces.hpp"

namespace ifom::oc {

Occupancy::Occupancy(const config::Line &line) : line_(line) {
  for (const auto &section : line_.sections) {
    sections_.push_back({section.id, section.track_id, section.start_m, section.end_m, false, {}});
  }
  for (const auto &sw : line_.switches) {
    switches_.push_back({sw.id, sw.initially_reverse, false, "", false});
  }
}

Occupancy::Changes Occupancy::update(const std::vector<VehicleExtent> &extents) {
  Changes changes;
  for (auto &section : sections_) {
    SectionStatus next = section;
    next.vehicles.clear();
    for (const auto &extent : extents) {
      if (extent.track_id == section.track_id &&
          extent_overlaps(line_, extent.rear_m, extent.front_m, section.start_m, section.end_m)) {
        next.vehicles.push_back(extent.vehicle_id);
      }
    }
    next.occupied = !next.vehicles.empty();
    if (first_update_ || next.vehicles != section.vehicles) {
      section = next;
      changes.sections.push_back(section);
    }
  }
  for (std::size_t i = 0; i < switches_.size(); ++i) {
    const auto &sw = line_.switches[i];
    bool occupied = false;
    for (const auto &extent : extents) {
      const bool on_main = extent.track_id == line_.main_track_id &&
                           extent_overlaps(line_, extent.rear_m, extent.front_m, sw.position_m,
                                           sw.position_m + sw.length_m);
      occupied = occupied || on_main;
    }
    if (first_update_ || occupied != switches_[i].occupied) {
      switches_[i].occupied = occupied;
      changes.switches.push_back(switches_[i]);
    }
  }
  first_update_ = false;
  return changes;
}

} // namespace ifom::oc
