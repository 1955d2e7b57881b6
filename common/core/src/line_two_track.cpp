#include "ifom/common/line_pieces.hpp"

#include <utility>
#include <vector>

namespace ifom {

void expand_two_track(config::Line &line, const config::TurningLoops &loops) {
  using namespace config;
  const double up_m = line.length_m;
  const double loop_m = loops.length_m;
  const double down_end_m = 2.0 * up_m + loop_m; // DOWN: x = down_end_m - p
  struct Stretch {
    double start_m;
    double end_m;
  };
  const auto mirror = [down_end_m](double start_m, double end_m) {
    return Stretch{down_end_m - end_m, down_end_m - start_m};
  };

  std::vector<Station> stations;
  std::vector<Station> downs;
  for (const auto &st : line.stations) {
    Station up = st;
    up.id += "-up";
    up.name += " (up)";
    stations.push_back(up);
    Station down = st;
    down.id += "-down";
    down.name += " (down)";
    down.stopping_point_m = down_end_m - (st.stopping_point_m - st.platform_length_m);
    downs.push_back(down);
  }
  stations.insert(stations.end(), downs.rbegin(), downs.rend());
  line.stations = std::move(stations);

  const auto loop_curve = [&](double start_m) {
    return Curve{
        start_m, start_m + loop_m, loops.radius_m, loops.superelevation_rad, loops.transition_m, 1};
  };
  std::vector<Curve> curves = line.curves;
  curves.push_back(loop_curve(up_m));
  for (auto c = line.curves.rbegin(); c != line.curves.rend(); ++c) {
    const Stretch m = mirror(c->start_m, c->end_m);
    curves.push_back(
        {m.start_m, m.end_m, c->radius_m, c->superelevation_rad, c->transition_m, -c->direction});
  }
  curves.push_back(loop_curve(down_end_m));
  line.curves = std::move(curves);

  std::vector<Gradient> gradients = line.gradients;
  for (auto g = line.gradients.rbegin(); g != line.gradients.rend(); ++g) {
    const Stretch m = mirror(g->start_m, g->end_m);
    gradients.push_back({m.start_m, m.end_m, -g->slope});
  }
  line.gradients = std::move(gradients);

  std::vector<Tunnel> tunnels;
  for (const auto &t : line.tunnels) {
    tunnels.push_back({t.id + "-up", t.start_m, t.end_m});
  }
  for (auto t = line.tunnels.rbegin(); t != line.tunnels.rend(); ++t) {
    const Stretch m = mirror(t->start_m, t->end_m);
    tunnels.push_back({t->id + "-down", m.start_m, m.end_m});
  }
  line.tunnels = std::move(tunnels);

  std::vector<SpeedLimit> limits = line.speed_limits;
  limits.push_back({up_m, up_m + loop_m, loops.limit_mps});
  for (auto l = line.speed_limits.rbegin(); l != line.speed_limits.rend(); ++l) {
    const Stretch m = mirror(l->start_m, l->end_m);
    limits.push_back({m.start_m, m.end_m, l->limit_mps});
  }
  limits.push_back({down_end_m, down_end_m + loop_m, loops.limit_mps});
  line.speed_limits = std::move(limits);

  line.pieces = {{"UP", 0.0, up_m, 1},
                 {"LOOP-D", up_m, up_m + loop_m, 0},
                 {"DOWN", up_m + loop_m, down_end_m, -1},
                 {"LOOP-A", down_end_m, down_end_m + loop_m, 0}};
  line.length_m = down_end_m + loop_m;
  line.tracks.front().length_m = line.length_m;
}

int station_direction(const config::Line &line, const config::Station &station) {
  const config::TrackPiece *piece = piece_at(line, station.stopping_point_m);
  return piece != nullptr && piece->direction < 0 ? -1 : 1;
}

} // namespace ifom
