#include "ifom/common/config.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <stdexcept>

namespace ifom::config {

bool share_a_switch(const Route &a, const Route &b) {
  for (const auto &x : a.switches) {
    for (const auto &y : b.switches) {
      if (x.switch_id == y.switch_id) {
        return true;
      }
    }
  }
  return false;
}

const Track *Line::track(const std::string &track_id) const {
  const auto found =
      std::find_if(tracks.begin(), tracks.end(), [&](const Track &t) { return t.id == track_id; });
  return found == tracks.end() ? nullptr : &*found;
}

const StablingPoint *Line::stabling_point(const std::string &point_id) const {
  const auto found = std::find_if(stabling_points.begin(), stabling_points.end(),
                                  [&](const StablingPoint &p) { return p.id == point_id; });
  return found == stabling_points.end() ? nullptr : &*found;
}

bool Line::has_stabling_points(const std::string &track_id) const {
  return std::any_of(stabling_points.begin(), stabling_points.end(),
                     [&](const StablingPoint &p) { return p.track_id == track_id; });
}

std::uint32_t Scenario::final_step() const {
  return static_cast<std::uint32_t>(std::llround(duration_s / period_s));
}

double Scenario::recording_estimate_bytes() const {
  const double vehicle_count = static_cast<double>(vehicles.size());
  const double cycles =
      std::floor(static_cast<double>(final_step()) /
                 static_cast<double>(std::max<std::uint32_t>(1, interlocking_cycle_steps()))) +
      1.0;
  return kRecordedBytesPerVehicleStep * vehicle_count * (static_cast<double>(final_step()) + 1.0) +
         kJournalBytesPerVehicleCycle * vehicle_count * cycles;
}

std::uint32_t Scenario::interlocking_cycle_steps() const {
  return static_cast<std::uint32_t>(std::llround(line.interlocking_cycle_s / period_s));
}

std::uint32_t Scenario::ats_cycle_steps() const {
  return supervision ? static_cast<std::uint32_t>(std::llround(supervision->ats_cycle_s / period_s))
                     : 0;
}

const ScenarioVehicle &Scenario::vehicle(const std::string &id) const {
  for (const auto &v : vehicles) {
    if (v.id == id) {
      return v;
    }
  }
  throw std::out_of_range("scenario '" + name + "' has no vehicle with id '" + id + "'");
}

const V2VLinkParams &V2VChannelParams::link_of(const std::string &from,
                                               const std::string &to) const {
  for (const auto &o : links) {
    if (o.from == from && o.to == to) {
      return o.params;
    }
  }
  return link;
}

const Formation *Scenario::formation_of(const std::string &vehicle_id) const {
  for (const auto &formation : formations) {
    for (const auto &member : formation.members) {
      if (member == vehicle_id) {
        return &formation;
      }
    }
  }
  return nullptr;
}

double Scenario::stop_offset_m(const std::string &vehicle_id) const {
  const Formation *formation = formation_of(vehicle_id);
  double offset_m = 0.0;
  if (formation == nullptr) {
    return offset_m;
  }
  for (std::size_t k = 1; k < formation->members.size(); ++k) {
    offset_m += vehicle(formation->members[k - 1]).params.length_m +
                controller_of(vehicle(formation->members[k])).standstill_distance_m;
    if (formation->members[k] == vehicle_id) {
      break;
    }
  }
  return formation->members.front() == vehicle_id ? 0.0 : offset_m;
}

const ControllerParams &Scenario::controller_of(const ScenarioVehicle &v) const {
  return v.controller ? *v.controller : controller;
}

double SupervisionParams::vehicle_capacity_pph() const {
  constexpr double seconds_per_hour = 3600.0;
  return vehicle_capacity_pax * seconds_per_hour / cycle_time_s;
}

SpeedCurvePoint speed_curve_at(const SpeedCurve &curve, double time_s) {
  const auto &times = curve.time_s;
  const auto &speeds = curve.speed_mps;
  if (times.empty()) {
    return {};
  }
  if (time_s <= times.front()) {
    return {speeds.front(), 0.0};
  }
  if (time_s >= times.back()) {
    return {speeds.back(), 0.0};
  }
  const auto upper = std::upper_bound(times.begin(), times.end(), time_s);
  const auto i = static_cast<std::size_t>(std::distance(times.begin(), upper)) - 1;
  const double slope_mps2 = (speeds[i + 1] - speeds[i]) / (times[i + 1] - times[i]);
  return {speeds[i] + slope_mps2 * (time_s - times[i]), slope_mps2};
}

const ServiceBand *ServicePlan::band_at(double t_s) const {
  for (const auto &band : bands) {
    if (t_s >= band.start_s && t_s < band.end_s) {
      return &band;
    }
  }
  if (!bands.empty() && t_s == bands.back().end_s) {
    return &bands.back();
  }
  return nullptr;
}

} // namespace ifom::config
