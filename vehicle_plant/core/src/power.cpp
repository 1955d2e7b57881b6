#include "ifom/plant/power.hpp"

namespace ifom::plant {

PowerFlows power_flows(const config::VehicleParams &params, double traction_force_N,
                       double electric_brake_force_N, double speed_mps) {
  const double drive_efficiency = params.motor_efficiency * params.transmission_efficiency;
  PowerFlows flows;
  flows.traction_mechanical_W = traction_force_N * speed_mps;
  flows.regenerated_W = electric_brake_force_N * speed_mps * drive_efficiency;
  flows.battery_W = flows.traction_mechanical_W / drive_efficiency + params.auxiliary_power_W -
                    flows.regenerated_W;
  return flows;
}

double battery_current_A(const config::VehicleParams &params, double battery_power_W) {
  return battery_power_W / params.battery_voltage_V;
}

double battery_soc(const config::VehicleParams &params, double battery_energy_J) {
  return params.battery_initial_soc - battery_energy_J / params.battery_capacity_J;
}

} // namespace ifom::plant
