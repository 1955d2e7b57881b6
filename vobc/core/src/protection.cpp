#include "ifom/vobc/protection.hpp"

#include "ifom/common/constants.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ifom::vobc {

std::vector<LowerLimit> lower_limits_ahead(const LineGeometry &geometry, double from_m, double to_m,
                                           double max_speed_mps) {
  std::vector<LowerLimit> out;
  for (const auto &change : geometry.limit_changes(from_m, to_m)) {
    const double just_before_m =
        std::nextafter(change.start_m, -std::numeric_limits<double>::infinity());
    const double before_mps = std::min(geometry.speed_limit_at(just_before_m), max_speed_mps);
    const double limit_mps = std::min(change.limit_mps, max_speed_mps);
    if (limit_mps < before_mps) {
      out.push_back({change.start_m, limit_mps});
    }
  }
  return out;
}

double steepest_downhill_slope(const LineGeometry &geometry, double from_m, double to_m) {
  return std::min(0.0, geometry.min_grade(from_m, to_m));
}

Protection::Protection(const config::ControllerParams &controller,
                       const config::VehicleParams &vehicle, const LineGeometry &geometry,
                       double gravity_mps2)
    : controller_(controller), vehicle_(vehicle), geometry_(geometry), gravity_mps2_(gravity_mps2) {
}

double Protection::permitted_speed_over(double rear_m, double front_m) const {
  return std::min(geometry_.speed_limit_over(rear_m, front_m), vehicle_.max_speed_mps);
}

BrakingCurve Protection::emergency_curve(double from_m, double to_m) const {
  const double downhill_slope = steepest_downhill_slope(geometry_, from_m, to_m);
  return BrakingCurve{vehicle_.emergency_brake_deceleration_mps2 + gravity_mps2_ * downhill_slope,
                      vehicle_.emergency_brake_idle_time_s, 0.0};
}

double Protection::supervised_location_m(double end_of_authority_m) const {
  return end_of_authority_m + controller_.safety_margin_m;
}

ProtectionStatus Protection::supervise(const MeasuredState &state,
                                       std::optional<double> end_of_authority_m,
                                       std::optional<double> rear_m_override) {
  const double front_m = state.position_m;
  const double rear_m = front_m - vehicle_.length_m; // the EB curves: own grade only
  const double supervised_rear_m = std::min(rear_m_override.value_or(rear_m), rear_m);
  const double speed_mps = state.speed_mps;

  ProtectionStatus status;
  status.permitted_speed_front_mps = permitted_speed_over(front_m, front_m);
  status.permitted_speed_mps = permitted_speed_over(supervised_rear_m, front_m);
  status.eb_intervention_speed_mps =
      status.permitted_speed_mps + controller_.overspeed_eb_margin_mps;

  const double horizon_m =
      end_of_authority_m ? supervised_location_m(*end_of_authority_m) : geometry_.line().length_m;
  for (const auto &limit :
       lower_limits_ahead(geometry_, front_m, horizon_m, vehicle_.max_speed_mps)) {
    // Below the limit's own EB speed there is nothing to intervene on.
    const double limit_eb_mps = limit.limit_mps + controller_.overspeed_eb_margin_mps;
    const BrakingCurve curve = emergency_curve(rear_m, limit.start_m);
    status.eb_intervention_speed_mps =
        std::min(status.eb_intervention_speed_mps,
                 std::max(limit_eb_mps, curve.speed_mps(limit.start_m - front_m, limit_eb_mps)));
  }
  if (end_of_authority_m) {
    const double supervised_m = supervised_location_m(*end_of_authority_m);
    const BrakingCurve curve = emergency_curve(rear_m, supervised_m);
    status.eb_intervention_speed_mps =
        std::min(status.eb_intervention_speed_mps, curve.speed_mps(supervised_m - front_m, 0.0));
  }

  if (speed_mps > status.eb_intervention_speed_mps) {
    emergency_brake_latched_ = true;
  } else if (emergency_brake_latched_ && speed_mps < kStandstillSpeed_mps) {
    emergency_brake_latched_ = false;
  }

  if (speed_mps > status.permitted_speed_mps) {
    service_brake_intervention_ = true;
  } else if (speed_mps <= status.permitted_speed_mps - controller_.limit_margin_mps) {
    service_brake_intervention_ = false;
  }

  status.emergency_brake = emergency_brake_latched_;
  status.service_brake_intervention = service_brake_intervention_;
  return status;
}

} // namespace ifom::vobc
