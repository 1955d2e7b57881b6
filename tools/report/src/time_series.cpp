#include "ifom/report/time_series.hpp"

#include "ifom/common/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <system_error>

namespace ifom::report {

namespace {

// The header is line 1: data row r (from 0) of a series built in memory is line r + 2.
constexpr std::size_t kFirstDataLine = 2;

// The fields of one line of `file` (ifom/common/csv.hpp); a malformed line is bad input.
std::vector<std::string> split_fields(const std::string &line, const std::string &file,
                                      std::size_t line_number) {
  try {
    return csv::split(line, file, static_cast<int>(line_number));
  } catch (const csv::Error &error) {
    throw InputError(file, error.where_and_what());
  }
}

std::string trimmed(const std::string &text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string::npos) {
    return {};
  }
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

bool parse_number(const std::string &text, double &value) {
  const char *begin = text.data();
  const char *end = text.data() + text.size();
  if (begin != end && *begin == '+') {
    ++begin;
  }
  const auto result = std::from_chars(begin, end, value);
  return result.ec == std::errc() && result.ptr == end && begin != end;
}

} // namespace

InputError::InputError(const std::string &file, const std::string &message)
    : std::runtime_error(file + ": " + message) {}

TimeSeries TimeSeries::read_csv(const std::filesystem::path &csv_file) {
  const std::string file = csv_file.string();
  std::ifstream in(csv_file);
  if (!in) {
    throw InputError(file, "cannot open the file");
  }
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty()) {
    throw InputError(file, "no header line (the file is empty)");
  }
  std::vector<std::string> names;
  for (const auto &field : split_fields(line, file, 1)) {
    names.push_back(trimmed(field));
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i].empty()) {
      throw InputError(file, "line 1: column " + std::to_string(i + 1) + " has no name");
    }
    if (std::find(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(i), names[i]) !=
        names.begin() + static_cast<std::ptrdiff_t>(i)) {
      throw InputError(file, "line 1: duplicate column '" + names[i] + "'");
    }
  }
  std::vector<std::vector<double>> columns(names.size());
  std::vector<std::size_t> lines;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (trimmed(line).empty()) {
      continue;
    }
    const auto fields = split_fields(line, file, line_number);
    if (fields.size() != names.size()) {
      throw InputError(file, "line " + std::to_string(line_number) + ": " +
                                 std::to_string(fields.size()) + " values, the header has " +
                                 std::to_string(names.size()) + " columns");
    }
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double value = 0.0;
      const std::string cell = trimmed(fields[c]);
      if (!parse_number(cell, value)) {
        throw InputError(file, "line " + std::to_string(line_number) + ", column '" + names[c] +
                                   "': not a number: '" + cell + "'");
      }
      columns[c].push_back(value);
    }
    lines.push_back(line_number);
  }
  TimeSeries series(file, std::move(names), std::move(columns));
  series.lines_ = std::move(lines);
  return series;
}

TimeSeries::TimeSeries(std::string source, std::vector<std::string> names,
                       std::vector<std::vector<double>> columns)
    : source_(std::move(source)), names_(std::move(names)), columns_(std::move(columns)) {
  if (names_.size() != columns_.size()) {
    throw InputError(source_, "internal: " + std::to_string(names_.size()) + " names for " +
                                  std::to_string(columns_.size()) + " columns");
  }
  for (std::size_t c = 0; c < columns_.size(); ++c) {
    if (columns_[c].size() != rows()) {
      throw InputError(source_, "column '" + names_[c] + "' has " +
                                    std::to_string(columns_[c].size()) + " values, expected " +
                                    std::to_string(rows()));
    }
  }
  for (std::size_t r = 0; r < rows(); ++r) {
    lines_.push_back(r + kFirstDataLine);
  }
}

std::size_t TimeSeries::rows() const {
  return columns_.empty() ? 0 : columns_.front().size();
}

bool TimeSeries::has_column(const std::string &name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double> &TimeSeries::column(const std::string &name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    throw InputError(source_, "missing column '" + name + "'");
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

const std::vector<double> &TimeSeries::finite_column(const std::string &name) const {
  const auto &values = column(name);
  for (std::size_t r = 0; r < values.size(); ++r) {
    if (!std::isfinite(values[r])) {
      throw InputError(source_, "line " + std::to_string(lines_[r]) + ", column '" + name +
                                    "': not a finite number");
    }
  }
  return values;
}

} // namespace ifom::report
