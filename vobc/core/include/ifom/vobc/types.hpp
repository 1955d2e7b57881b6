// Plain values the VOBC core takes and returns. They mirror the fields of the DDS types
// (idl/ifom.idl) the core needs; the DDS node converts, the core never sees DDS types.
#pragma once

#include "ifom/common/config.hpp"

#include <cstdint>
#include <string>

namespace ifom::vobc {

// What produced the traction/brake demand (mirrors ifom::msg::ControlSource).
enum class ControlSource {
  none,         // no demand: no operation command yet
  speed_curve,  // tracking the external speed curve
  ato,          // ATO cruising profile
  station_stop, // braking to the stopping point
  dwell,        // standing at a station, holding brake applied
  formation,    // formation follower (artificial potential field)
  protection    // protection overrides the driving function
};

// Mirrors ifom::msg::OperationMode.
enum class OperationMode { inactive, svom, ifom };

// The operation command in force (mirrors ifom::msg::OperationCommand).
struct OperationCommand {
  std::uint32_t revision{};  // increases with every new command [-]
  double effective_time_s{}; // applied from the first step at or after this time [s]
  OperationMode mode{OperationMode::svom};
  config::DrivingProfile profile{config::DrivingProfile::ato};
  std::string destination_station; // station id where the run ends
  double departure_time_s{};       // earliest departure from the current station [s]
  // formation (IFOM); a follower is one with position_in_formation > 0
  std::string formation_id;             // empty in SVOM
  std::uint8_t position_in_formation{}; // 0 = leader or single vehicle [-]
  std::uint8_t formation_size{1};       // [-]
  std::string vehicle_ahead_id;         // empty for a leader or single vehicle
  std::string formation_rear_id;        // the formation's last member, for its leader
  double standstill_distance_m{};       // d_stop of Eq. 24 [m]
  double time_gap_s{};                  // t_s of Eq. 24 [s]
  // The vehicle's mass (empty + passengers) from effective_time_s on, the ATS's at a stop
  // (Vobc::set_mass_kg); 0: unchanged [kg]
  double mass_kg{};
};

// The vehicle's own measured state (from ifom::msg::VehicleState).
struct MeasuredState {
  double position_m{};        // front chainage [m]
  double speed_mps{};         // >= 0 [m/s]
  double acceleration_mps2{}; // [m/s^2]
};

} // namespace ifom::vobc
