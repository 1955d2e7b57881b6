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
// stops.csv: one row per vehicle of a unit at each passenger stop (the passenger model,
// ats/core passengers.hpp). unit_id is the formation id, or the vehicle id of a single
// vehicle; alighted, boarded, on_board (after the stop), waiting_after (on the platform
// when the unit leaves) and left_behind [passengers]; load_kg = on_board x mass per
// passenger [kg]; dwell_s the unit's dwell and held_s of it the headway hold [s];
// early_s how early the unit was against the plan's headway [s] (negative: late).
inline const std::vector<std::string_view> kStopColumns{
    "time_s",   "vehicle_id", "unit_id", "station_id", "direction", "alighted",      "boarded",
    "on_board", "load_kg",    "dwell_s", "held_s",     "early_s",   "waiting_after", "left_behind"};
// platforms.csv: one row per platform (station and direction) at the end of the run
// [passengers; waits in s]: arrived = boarded + waiting_end (conservation).
inline const std::vector<std::string_view> kPlatformColumns{
    "station_id",  "direction",   "arrived",     "boarded",   "alighted",
    "left_behind", "waiting_end", "mean_wait_s", "p95_wait_s"};

} // namespace ifom::records
