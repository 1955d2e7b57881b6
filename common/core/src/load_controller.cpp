#include "ifom/common/scenario_loader.hpp"

#include "loader_common.hpp"
#include "param_reader.hpp"

namespace ifom::config {

namespace fs = std::filesystem;
using detail::MapReader;

ControllerParams load_controller_params(const fs::path &controller_file) {
  ControllerParams c;
  const MapReader r = detail::param_file(controller_file, controller_spec(), {"follower_law"}, c);
  if (r.has("follower_law")) {
    c.follower_law =
        static_cast<FollowerLaw>(r.choice("follower_law", {"ifom_apf", "paper_apf", "ploeg_cacc"}));
  }
  detail::read_params(r, controller_spec(), c);
  check_follower_law(c);
  return c;
}

} // namespace ifom::config
