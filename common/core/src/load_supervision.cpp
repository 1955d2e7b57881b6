#include "ifom/common/scenario_loader.hpp"

#include "loader_common.hpp"
#include "param_reader.hpp"

namespace ifom::config {

namespace fs = std::filesystem;
using detail::MapReader;

SupervisionParams load_supervision_params(const fs::path &supervision_file) {
  SupervisionParams p;
  const MapReader r = detail::param_file(supervision_file, supervision_spec(), {}, p);
  detail::read_params(r, supervision_spec(), p);
  return p;
}

} // namespace ifom::config
