#include "ifom/common/line_pieces.hpp"
#include "ifom/common/scenario_loader.hpp"

#include "loader_common.hpp"
#include "param_reader.hpp"

#include <algorithm>
#include <array>

namespace ifom::config {

namespace fs = std::filesystem;
using detail::MapReader;
using detail::number_text;

namespace {

constexpr Bounds band_time{0.0, kMaxDuration_s, false, false}; // [0, 86400] s of day

// The parameters of the map `key` of r by spec into p.
template <typename Params>
void read_block(const MapReader &r, const std::string &key,
                const std::vector<ParamSpec<Params>> &spec, Params &p) {
  const MapReader block = r.map(key, detail::spec_keys(spec, {}));
  detail::read_params(block, spec, p);
}

std::vector<ServiceBand> read_bands(const MapReader &root) {
  std::vector<ServiceBand> bands;
  for (const auto &r :
       root.maps("bands", {"id", "start_s", "end_s", "source", "up", "down"}, true)) {
    ServiceBand band;
    band.id = detail::read_id(r, "id");
    if (detail::contains_id(bands, band.id)) {
      r.fail("id", "duplicate band id '" + band.id + "'");
    }
    band.start_s = r.number("start_s", band_time);
    if (!bands.empty() && band.start_s != bands.back().end_s) {
      r.fail("start_s", "must equal the previous band's end_s " + number_text(bands.back().end_s) +
                            " (bands are contiguous and in time order), got " +
                            number_text(band.start_s));
    }
    band.end_s = r.number("end_s", band_time);
    if (band.end_s <= band.start_s) {
      r.fail("end_s", "must be > start_s (" + number_text(band.start_s) + "), got " +
                          number_text(band.end_s));
    }
    (void)r.string("source");
    read_block(r, "up", service_band_spec(), band.up);
    read_block(r, "down", service_band_spec(), band.down);
    bands.push_back(band);
  }
  if (bands.empty()) {
    root.fail("bands", "a service plan needs at least one band");
  }
  return bands;
}

// Every station of the line once, each with its weights; every direction with a station
// has arrivals somewhere.
std::vector<StationWeights> read_stations(const MapReader &root, const Line &line) {
  const auto items = root.maps("stations", {"id", "arrival_weight", "alighting_weight"}, true);
  std::vector<StationWeights> stations;
  std::array<double, 2> arrivals{}; // [0] up, [1] down
  for (const auto &r : items) {
    StationWeights w;
    w.station_id = r.string("id");
    const auto station = std::find_if(line.stations.begin(), line.stations.end(),
                                      [&w](const Station &s) { return s.id == w.station_id; });
    if (station == line.stations.end()) {
      r.fail("id", "unknown station '" + w.station_id + "' (not in " + line.source_file + ")");
    }
    if (std::any_of(stations.begin(), stations.end(),
                    [&w](const StationWeights &o) { return o.station_id == w.station_id; })) {
      r.fail("id", "station '" + w.station_id + "' is named twice");
    }
    detail::read_params(r, station_weights_spec(), w);
    arrivals[ifom::station_direction(line, *station) < 0 ? 1 : 0] += w.arrival_weight;
    stations.push_back(w);
  }
  for (const auto &station : line.stations) {
    if (std::none_of(stations.begin(), stations.end(),
                     [&station](const StationWeights &w) { return w.station_id == station.id; })) {
      root.fail("stations", "station '" + station.id + "' of " + line.source_file +
                                " has no weights (every station of the line is named once)");
    }
  }
  for (const auto &station : line.stations) {
    const double sum = arrivals[ifom::station_direction(line, station) < 0 ? 1 : 0];
    if (!(sum > 0.0)) {
      root.fail("stations", std::string("the arrival weights of the ") +
                                (ifom::station_direction(line, station) < 0 ? "down" : "up") +
                                " direction sum to 0 (no passenger would arrive)");
    }
  }
  return stations;
}

// A departure of the direction `key` inside the bands.
void check_inside_bands(const MapReader &root, const std::string &key, double t_s,
                        const std::vector<ServiceBand> &bands) {
  if (t_s < bands.front().start_s || t_s > bands.back().end_s) {
    root.fail(key, "must lie inside the bands [" + number_text(bands.front().start_s) + ", " +
                       number_text(bands.back().end_s) + "] s of day, got " + number_text(t_s));
  }
}

} // namespace

ServicePlan load_service_plan(const fs::path &service_file, const Line &line) {
  ServicePlan plan;
  const MapReader root = detail::param_file(service_file, service_spec(),
                                            {"up", "down", "bands", "stations"}, plan.params);
  plan.source_file = plan.params.source_file;
  plan.description = root.string_or("description", "");
  detail::read_params(root, service_spec(), plan.params);
  read_block(root, "up", service_direction_spec(), plan.up);
  read_block(root, "down", service_direction_spec(), plan.down);
  plan.bands = read_bands(root);
  if (plan.params.day_start_s < plan.bands.front().start_s ||
      plan.params.day_start_s >= plan.bands.back().end_s) {
    root.fail("day_start_s.value", "must lie in the bands [" +
                                       number_text(plan.bands.front().start_s) + ", " +
                                       number_text(plan.bands.back().end_s) + ") s of day, got " +
                                       number_text(plan.params.day_start_s));
  }
  for (const auto &[key, direction] : {std::pair{"up", &plan.up}, std::pair{"down", &plan.down}}) {
    const std::string name(key);
    check_inside_bands(root, name + ".first_departure_s.value", direction->first_departure_s,
                       plan.bands);
    check_inside_bands(root, name + ".last_departure_s.value", direction->last_departure_s,
                       plan.bands);
  }
  plan.stations = read_stations(root, line);
  return plan;
}

} // namespace ifom::config
