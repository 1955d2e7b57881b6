// Loading and validation of the configuration files into the plain structs of
// config.hpp. Every rule is listed in docs/configuration.md. A file that breaks a
// rule throws ConfigError naming the file, the field path and what is wrong.
#pragma once

#include "ifom/common/config.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>

namespace ifom::config {

class ConfigError : public std::runtime_error {
public:
  // what() == "<file>: <field>: <message>"; field is "" for file-level errors
  // (unreadable file, malformed YAML), then what() == "<file>: <message>".
  ConfigError(std::string file, std::string field, const std::string &message);

  const std::string &file() const { return file_; }
  const std::string &field() const { return field_; }

private:
  std::string file_;
  std::string field_;
};

// The scenario and everything it names (line, controller, vehicle files, speed
// curves), by paths relative to the file that names them. Cross-checks included
// (station ids, loads against payload, speed curves against the vehicle).
Scenario load_scenario(const std::filesystem::path &scenario_file);

// The parts, each checked on its own.
Line load_line(const std::filesystem::path &line_file);
VehicleParams load_vehicle_params(const std::filesystem::path &vehicle_file);
ControllerParams load_controller_params(const std::filesystem::path &controller_file);
SupervisionParams load_supervision_params(const std::filesystem::path &supervision_file);
SpeedCurve load_speed_curve(const std::filesystem::path &csv_file);
// A service plan, checked against the line it runs on (station ids, the directions'
// arrivals) and on its own (bands contiguous, departures inside them, dwell bounds).
ServicePlan load_service_plan(const std::filesystem::path &service_file, const Line &line);

} // namespace ifom::config
