// The columns of the ATS's records <run>/operation/*.csv (ats/README.md), written by the
// ATS node and read by the report: defined here once.
#pragma once

#include <string_view>
#include <vector>

namespace ifom::records {

// capacity.csv: one row per direction every judgment (10 s).
inline const std::vector<std::string_view> kCapacityColumns{
    "time_s",     "direction",    "kp",        "kc", "kq", "vehicles_in_service",
    "formations", "capacity_pph", "demand_pph"};
// decisions.csv: one row per mode decision; reason is quoted free text.
inline const std::vector<std::string_view> kDecisionColumns{
    "time_s", "direction", "decision", "vehicle_change", "kp", "kc", "carried_out", "reason"};
// orders.csv: one row per operation order the ATS published.
inline const std::vector<std::string_view> kOrderColumns{
    "effective_time_s", "vehicle_id", "revision",         "mode",
    "formation_id",     "position",   "vehicle_ahead_id", "destination"};

} // namespace ifom::records
