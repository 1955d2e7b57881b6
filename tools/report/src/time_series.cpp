#include "ifom/report/time_series.hpp"

#include "ifom/common/csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ifom::report {

namespace {

// The header is line 1: data row r (from 0) of a series built in memory is line r + 2.
constexpr std::size_t kFirstDataLine = 2;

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

std::vector<std::string> column_names(std::initializer_list<std::string_view> names) {
  return {names.begin(), names.end()};
}

InputError::InputError(const std::string &file, const std::string &message)
    : std::runtime_error(file + ": " + message) {}

TimeSeries TimeSeries::read_csv(const std::filesystem::path &csv_file) {
  const std::string file = csv_file.string();
  csv::Table table;
  try {
    table = csv::read_table(csv_file);
  } catch (const csv::Error &error) {
    throw InputError(file, error.where_and_what());
  }
  std::vector<std::vector<double>> columns(table.columns.size());
  std::vector<std::size_t> lines;
  for (const csv::Row &row : table.rows) {
    for (std::size_t c = 0; c < row.fields.size(); ++c) {
      double value = 0.0;
      const std::string cell = trimmed(row.fields[c]);
      if (!parse_number(cell, value)) {
        throw InputError(file, "line " + std::to_string(row.line) + ", column '" +
                                   table.columns[c] + "': not a number: '" + cell + "'");
      }
      columns[c].push_back(value);
    }
    lines.push_back(static_cast<std::size_t>(row.line));
  }
  TimeSeries series(file, std::move(table.columns), std::move(columns));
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

bool TimeSeries::has_column(std::string_view name) const {
  return std::find(names_.begin(), names_.end(), name) != names_.end();
}

const std::vector<double> &TimeSeries::column(std::string_view name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  if (it == names_.end()) {
    throw InputError(source_, "missing column '" + std::string(name) + "'");
  }
  return columns_[static_cast<std::size_t>(it - names_.begin())];
}

const std::vector<double> &TimeSeries::finite_column(std::string_view name) const {
  const auto &values = column(name);
  for (std::size_t r = 0; r < values.size(); ++r) {
    if (!std::isfinite(values[r])) {
      throw InputError(source_, "line " + std::to_string(lines_[r]) + ", column '" +
                                    std::string(name) + "': not a finite number");
    }
  }
  return values;
}

} // namespace ifom::report
