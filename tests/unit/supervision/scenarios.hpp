// A scenario of the repository's scenarios folder, loaded, for the supervision tests.
#pragma once

#include "ifom/common/scenario_loader.hpp"

#include "source_dir.hpp"

namespace ifom::ats::test {

inline config::Scenario scenario(const char *name) {
  return config::load_scenario(ifom::test::kSource / "scenarios" / name);
}

} // namespace ifom::ats::test
