// A recorded time series: the CSV a vehicle plant writes, one row per control step,
// read into named columns of numbers. Columns are found by the header's names, so
// a file may carry more columns than a reader needs and in any order.
#pragma once

#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ifom::report {

// Bad input: a file that is missing, unreadable or does not hold what the report
// needs. what() == "<file>: <message>".
class InputError : public std::runtime_error {
public:
  InputError(const std::string &file, const std::string &message);
};

// Column names as TimeSeries takes them, e.g. from the records::column constants.
std::vector<std::string> column_names(std::initializer_list<std::string_view> names);

class TimeSeries {
public:
  // Reads a CSV file: a header line of unique, non-empty column names, then rows of
  // as many numbers (0/1 for booleans). Empty lines are skipped. Throws InputError
  // naming the file, the line and the column of the first cell that is not a number.
  static TimeSeries read_csv(const std::filesystem::path &csv_file);

  // From columns already in memory (all of the same length); for tests and tools.
  TimeSeries(std::string source, std::vector<std::string> names,
             std::vector<std::vector<double>> columns);

  const std::string &source() const { return source_; }
  const std::vector<std::string> &names() const { return names_; }
  std::size_t rows() const;
  bool has_column(std::string_view name) const;

  // The column's values; throws InputError naming the file and the column if the
  // header has no such column.
  const std::vector<double> &column(std::string_view name) const;
  // As column(), and also throws if a value is NaN or infinite (naming its line).
  const std::vector<double> &finite_column(std::string_view name) const;

private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::vector<double>> columns_;
  std::vector<std::size_t> lines_; // file line of each row, for messages
};

} // namespace ifom::report
