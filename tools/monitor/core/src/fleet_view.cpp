#include "ifom/monitor/fleet_view.hpp"

#include "ifom/ats/ats_core.hpp"
#include "ifom/ats/mode_decision.hpp"
#include "ifom/common/line_pieces.hpp"

#include <algorithm>
#include <cctype>
#include <iomanip>
#include <sstream>
#include <tuple>

namespace ifom::monitor {
namespace {

constexpr const char *kUnknown = "-";

std::string fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string fixed(const std::optional<double> &value, int decimals) {
  return value ? fixed(*value, decimals) : kUnknown;
}

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

bool earlier(const EventLine &a, const EventLine &b) {
  return std::tie(a.sim_time_s, a.source, a.sequence) <
         std::tie(b.sim_time_s, b.source, b.sequence);
}

// Columns padded to their widest cell, numbers (right_aligned) flush right.
void write_table(std::ostringstream &out, const std::vector<std::vector<std::string>> &cells,
                 const std::vector<bool> &right_aligned) {
  std::vector<std::size_t> width(right_aligned.size(), 0);
  for (const auto &row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      width[c] = std::max(width[c], row[c].size());
    }
  }
  for (const auto &row : cells) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const std::string pad(width[c] - row[c].size(), ' ');
      line += c == 0 ? "" : "  ";
      line += right_aligned[c] ? pad + row[c] : row[c] + pad;
    }
    while (!line.empty() && line.back() == ' ') {
      line.pop_back();
    }
    out << line << '\n';
  }
}

const char *severity_mark(EventLine::Severity severity) {
  switch (severity) {
  case EventLine::Severity::info:
    return " ";
  case EventLine::Severity::warning:
    return "!";
  case EventLine::Severity::fault:
    return "F";
  }
  return " ";
}

} // namespace

std::vector<std::string> run_participants(const config::Scenario &scenario) {
  std::vector<std::string> names{"oc", "ats"};
  for (const auto &vehicle : scenario.vehicles) {
    names.push_back("plant." + vehicle.id);
    names.push_back("vobc." + vehicle.id);
  }
  return names;
}

FleetView::FleetView(const config::Scenario &scenario, std::size_t event_lines)
    : scenario_(scenario), geometry_(scenario.line), event_lines_(event_lines) {}

void FleetView::on_state(const VehicleReading &reading) {
  if (std::none_of(scenario_.vehicles.begin(), scenario_.vehicles.end(),
                   [&](const config::ScenarioVehicle &v) { return v.id == reading.vehicle_id; })) {
    return;
  }
  auto [held, added] = states_.try_emplace(reading.vehicle_id, reading);
  if (!added && reading.step >= held->second.step) {
    held->second = reading;
  }
}

void FleetView::on_order(const ats::OperationOrder &order) {
  if (std::none_of(scenario_.vehicles.begin(), scenario_.vehicles.end(),
                   [&](const config::ScenarioVehicle &v) { return v.id == order.vehicle_id; })) {
    return; // the marker "*" among them
  }
  auto [held, added] = orders_.try_emplace(order.vehicle_id, order);
  if (!added && order.revision >= held->second.revision) {
    held->second = order;
  }
}

void FleetView::on_capacity(const ats::CapacityRecord &record) {
  auto [held, added] = capacity_.try_emplace(record.direction, record);
  if (!added && record.time_s >= held->second.time_s) {
    held->second = record;
  }
}

void FleetView::on_event(const EventLine &event) {
  const bool seen = std::any_of(events_.begin(), events_.end(), [&](const EventLine &e) {
    return e.source == event.source && e.sequence == event.sequence;
  });
  if (seen || event_lines_ == 0) {
    return;
  }
  events_.insert(std::upper_bound(events_.begin(), events_.end(), event, earlier), event);
  if (events_.size() > event_lines_) {
    events_.erase(events_.begin());
  }
}

void FleetView::on_status(const ParticipantStatus &status) {
  auto [held, added] = statuses_.try_emplace(status.participant, status);
  // A state change is written at the step it happens: FINISHED and FAULT at the last
  // step, so the later or equal step is the newer sample.
  if (!added && status.step >= held->second.step) {
    held->second = status;
  }
}

std::vector<std::string> FleetView::unseen_vehicles() const {
  std::vector<std::string> unseen;
  for (const auto &vehicle : scenario_.vehicles) {
    if (states_.count(vehicle.id) == 0) {
      unseen.push_back(vehicle.id);
    }
  }
  return unseen;
}

std::vector<std::string> FleetView::missing() const {
  std::vector<std::string> out;
  for (const auto &vehicle : scenario_.vehicles) {
    if (states_.count(vehicle.id) == 0) {
      out.push_back(vehicle.id + " state");
    }
    if (orders_.count(vehicle.id) == 0) {
      out.push_back(vehicle.id + " order");
    }
  }
  if (scenario_.supervision && capacity_.empty()) {
    out.emplace_back("capacity");
  }
  return out;
}

RunState FleetView::run_state() const {
  bool all_finished = true;
  for (const auto &name : run_participants(scenario_)) {
    const auto found = statuses_.find(name);
    if (found == statuses_.end()) {
      all_finished = false;
      continue;
    }
    if (found->second.state == ParticipantStatus::State::fault) {
      return {RunState::Kind::fault, name + ": " + found->second.detail};
    }
    all_finished = all_finished && found->second.state == ParticipantStatus::State::finished;
  }
  return {all_finished ? RunState::Kind::finished : RunState::Kind::running, ""};
}

std::vector<FleetRow> FleetView::rows() const {
  std::vector<FleetRow> rows;
  for (const auto &vehicle : scenario_.vehicles) {
    FleetRow row;
    row.vehicle_id = vehicle.id;
    row.mode = kUnknown;
    row.formation = kUnknown;
    row.destination = kUnknown;
    row.track = kUnknown;
    row.station = kUnknown;
    row.lap = kUnknown;
    if (const auto order = orders_.find(vehicle.id); order != orders_.end()) {
      const ats::OperationOrder &o = order->second;
      row.mode = upper(ats::mode_name(o.mode));
      if (o.mode == ats::Mode::ifom) {
        row.formation = o.formation_id + " " + std::to_string(o.position_in_formation + 1) + "/" +
                        std::to_string(o.formation_size);
      }
      if (!o.destination_station.empty()) {
        row.destination = o.destination_station;
      }
    }
    if (const auto state = states_.find(vehicle.id); state != states_.end()) {
      const VehicleReading &s = state->second;
      row.track = s.track_id;
      const bool main_track = s.track_id == scenario_.line.main_track_id;
      if (main_track) {
        if (const config::TrackPiece *piece = piece_at(scenario_.line, s.position_m)) {
          row.track += " " + piece->id;
        }
        if (const config::Station *station =
                geometry_.platform_at(s.position_m, ats::TrainDescriber::kPlatformCapture_m)) {
          row.station = station->id;
        }
      }
      row.position_m = s.position_m;
      row.speed_mps = s.speed_mps;
      row.load_kg = s.mass_kg - vehicle.params.empty_mass_kg;
      row.sim_time_s = s.sim_time_s;
      row.lap = std::to_string(s.lap);
    }
    rows.push_back(row);
  }
  return rows;
}

std::string FleetView::render() const {
  std::ostringstream out;
  double now_s = 0.0;
  for (const auto &[name, status] : statuses_) {
    now_s = std::max(now_s, status.sim_time_s);
  }
  for (const auto &[id, state] : states_) {
    now_s = std::max(now_s, state.sim_time_s);
  }
  const auto participants = run_participants(scenario_);
  const auto finished = std::count_if(participants.begin(), participants.end(), [&](auto &name) {
    const auto found = statuses_.find(name);
    return found != statuses_.end() && found->second.state == ParticipantStatus::State::finished;
  });
  const RunState run = run_state();
  out << "ifom_monitor: " << scenario_.name << ", simulated time " << fixed(now_s, 2) << " of "
      << fixed(scenario_.duration_s, 2) << " s, "
      << (run.kind == RunState::Kind::fault      ? "FAULT " + run.detail
          : run.kind == RunState::Kind::finished ? std::string("finished")
                                                 : std::string("running"))
      << " (" << finished << "/" << participants.size() << " participants finished)\n\n";

  std::vector<std::vector<std::string>> fleet{{"vehicle", "mode", "formation", "to", "track",
                                               "position_m", "station", "speed_mps", "load_kg",
                                               "lap", "at_s"}};
  for (const FleetRow &r : rows()) {
    fleet.push_back({r.vehicle_id, r.mode, r.formation, r.destination, r.track,
                     fixed(r.position_m, 1), r.station, fixed(r.speed_mps, 2), fixed(r.load_kg, 0),
                     r.lap, fixed(r.sim_time_s, 2)});
  }
  write_table(out, fleet,
              {false, false, false, false, false, true, false, true, true, false, true});

  out << '\n';
  if (capacity_.empty()) {
    out << "capacity: no judgment yet (the ATS judges with supervision parameters only)\n";
  } else {
    std::vector<std::vector<std::string>> capacity{
        {"direction", "Kp", "Kc", "Kq", "vehicles", "formations", "at_s"}};
    for (const auto &[direction, r] : capacity_) {
      capacity.push_back({ats::direction_name(direction), fixed(r.kp, 2), fixed(r.kc, 2),
                          fixed(r.kq, 2), std::to_string(r.fleet.vehicles_in_service),
                          std::to_string(r.fleet.formations), fixed(r.time_s, 1)});
    }
    write_table(out, capacity, {false, true, true, true, true, true, true});
  }

  out << "\nlatest events:\n";
  if (events_.empty()) {
    out << "  (none yet)\n";
  }
  for (const EventLine &e : events_) {
    out << severity_mark(e.severity) << ' ' << std::setw(9) << fixed(e.sim_time_s, 2) << " s  "
        << e.source << "  " << e.kind << (e.vehicle_id.empty() ? "" : " " + e.vehicle_id) << ": "
        << e.text << '\n';
  }
  return out.str();
}

} // namespace ifom::monitor
