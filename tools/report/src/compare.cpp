#include "ifom/report/compare.hpp"

#include "ifom/report/time_series.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ifom::report {

namespace {

// Decimals of the differences: at most this many, as many as the results show.
constexpr int kMaxDifferenceDecimals = 4;

// A scalar as the report wrote it ("-" for null or absent).
std::string text(const json::Json &value) {
  if (value.is_null()) {
    return "-";
  }
  if (value.is_string()) {
    return value.get<std::string>();
  }
  return json::dump_one_line(value);
}

std::string field(const json::Json &table, const std::string &key, const char *name) {
  if (!table.contains(key) || !table[key].contains(name)) {
    return "-";
  }
  return text(table[key][name]);
}

std::string verdict(const json::Json &table, const std::string &key) {
  if (!table.contains(key) || !table[key].contains("pass") || table[key]["pass"].is_null()) {
    return "-";
  }
  return table[key]["pass"].get<bool>() ? "pass" : "**fail**";
}

int decimals_of(const std::string &number) {
  const std::size_t dot = number.find('.');
  return dot == std::string::npos ? 0 : static_cast<int>(number.size() - dot - 1);
}

std::string difference(const json::Json &a, const json::Json &b, const std::string &key) {
  const auto number = [&key](const json::Json &table) -> const json::Json * {
    if (!table.contains(key) || !table[key].contains("result") ||
        !table[key]["result"].is_number()) {
      return nullptr;
    }
    return &table[key]["result"];
  };
  const json::Json *x = number(a);
  const json::Json *y = number(b);
  if (x == nullptr || y == nullptr) {
    return "-";
  }
  const int decimals =
      std::min(kMaxDifferenceDecimals, std::max(decimals_of(text(*x)), decimals_of(text(*y))));
  return json::fixed_text(y->get<double>() - x->get<double>(), decimals);
}

std::string heading(const json::Json &report, const std::string &label) {
  std::string name = "?";
  if (report.contains("scenario") && report["scenario"].contains("name")) {
    name = text(report["scenario"]["name"]);
  }
  const std::string status = report.contains("run_status") ? text(report["run_status"]) : "?";
  return label + ": scenario " + name + ", run " + status;
}

} // namespace

json::Json read_report(const std::filesystem::path &run) {
  const std::filesystem::path file = run / "report.json";
  std::ifstream in(file);
  if (!in) {
    throw InputError(file.string(),
                     "cannot be read (write it with ifom_report --run " + run.string() + ")");
  }
  json::Json report;
  try {
    report = json::Json::parse(in);
  } catch (const json::Json::parse_error &e) {
    throw InputError(file.string(), std::string("not JSON: ") + e.what());
  }
  if (!report.contains("table_1") || !report["table_1"].is_object()) {
    throw InputError(file.string(), "no table_1 object");
  }
  return report;
}

std::string compare_markdown(const json::Json &a, const std::string &label_a, const json::Json &b,
                             const std::string &label_b) {
  const json::Json &ta = a["table_1"];
  const json::Json &tb = b["table_1"];
  std::vector<std::string> keys;
  for (const auto &[key, row] : ta.items()) {
    keys.push_back(key);
  }
  for (const auto &[key, row] : tb.items()) {
    if (std::find(keys.begin(), keys.end(), key) == keys.end()) {
      keys.push_back(key);
    }
  }
  std::ostringstream md;
  md << "# Table 1 of two runs\n\n- A = " << heading(a, label_a)
     << "\n- B = " << heading(b, label_b)
     << "\n\nKeys as in report.json (docs/evaluation.md); limits and verdicts as each report "
        "gives them.\n\n"
     << "| index | unit | limit | A | A | B | B | B - A |\n"
     << "|---|---|---|---|---|---|---|---|\n";
  for (const auto &key : keys) {
    const json::Json &unit_table = ta.contains(key) ? ta : tb;
    std::string limit = field(ta, key, "limit");
    if (limit == "-") {
      limit = field(tb, key, "limit");
    }
    md << "| `" << key << "` | " << field(unit_table, key, "unit") << " | " << limit << " | "
       << field(ta, key, "result") << " | " << verdict(ta, key) << " | " << field(tb, key, "result")
       << " | " << verdict(tb, key) << " | " << difference(ta, tb, key) << " |\n";
  }
  return md.str();
}

std::string compare_runs(const std::filesystem::path &run_a, const std::filesystem::path &run_b) {
  const auto label = [](const std::filesystem::path &run) {
    const std::filesystem::path name =
        run.filename().empty() ? run.parent_path().filename() : run.filename();
    return "`" + name.string() + "`";
  };
  return compare_markdown(read_report(run_a), label(run_a), read_report(run_b), label(run_b));
}

} // namespace ifom::report
