#include "ifom/common/scenario_loader.hpp"

#include "loader_common.hpp"
#include "param_reader.hpp"

namespace ifom::config {

namespace fs = std::filesystem;
using detail::MapReader;

SupervisionParams load_supervision_params(const fs::path &supervision_file) {
  const std::string file = detail::display(supervision_file);
  const MapReader r(detail::parse_file(supervision_file), file, "",
                    detail::spec_keys(supervision_spec(), {"description"}));
  SupervisionParams p;
  p.source_file = file;
  (void)r.string_or("description", "");
  detail::read_params(r, supervision_spec(), p);
  return p;
}

} // namespace ifom::config
