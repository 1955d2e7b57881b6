// Table 1 of two runs side by side (ifom_report --compare RUN_A RUN_B): read from the
// runs' report.json files, which hold every Table 1 index with its result, limit,
// verdict and unit, so nothing is recomputed and the comparison shows what each report
// says.
#pragma once

#include "ifom/common/json.hpp"

#include <filesystem>
#include <string>

namespace ifom::report {

// The Markdown comparison: a heading naming both runs (scenario and status), then one
// row per Table 1 index of either run, in A's order followed by those only B has:
// | index | unit | limit | A | A pass | B | B pass | B - A |. A result a run does not
// have, or could not compute, is "-"; B - A only where both have a number.
std::string compare_markdown(const json::Json &a, const std::string &label_a, const json::Json &b,
                             const std::string &label_b);

// RUN/report.json as JSON. Throws InputError naming the file if it is missing, not
// JSON or without a table_1 object.
json::Json read_report(const std::filesystem::path &run);

// Reads RUN/report.json of both runs and returns compare_markdown(), labelled with the
// run folders' names. Throws InputError naming the file if one is missing, not JSON or
// without a table_1 object.
std::string compare_runs(const std::filesystem::path &run_a, const std::filesystem::path &run_b);

} // namespace ifom::report
