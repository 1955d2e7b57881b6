// Simple power system: battery, motor with inverter, transmission.
//   traction:  P_battery = F_t v / (eta_m eta_t) + P_aux
//   braking:   P_returned = F_e v eta_m eta_t   (electric brake force F_e)
// The battery is an ideal energy store at its nominal voltage: no internal
// resistance, no charge or discharge power limit, SOC not clamped.
#pragma once

#include "ifom/common/config.hpp"

namespace ifom::plant {

struct PowerFlows {
  double traction_mechanical_W{}; // F_t v at the wheel [W]
  double regenerated_W{};         // returned to the battery by the electric brake [W]
  double battery_W{};             // net power drawn from the battery (< 0 charging) [W]
};

PowerFlows power_flows(const config::VehicleParams &params, double traction_force_N,
                       double electric_brake_force_N, double speed_mps);

// Battery current at the nominal voltage, I = P / V, positive discharging [A].
double battery_current_A(const config::VehicleParams &params, double battery_power_W);

// SOC = initial SOC - net energy drawn / capacity [-].
double battery_soc(const config::VehicleParams &params, double battery_energy_J);

} // namespace ifom::plant
