// The CSV files the programs write and read (RFC 4180): fields separated by commas, a
// field with a comma, a quote or a line break in double quotes with its quotes
// doubled; the first line is the header of column names. Errors name the file and the
// line.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace ifom::csv {

// A malformed file: what() is "<file>: line <n>: <message>".
class Error : public std::runtime_error {
public:
  Error(std::string file, int line, const std::string &message);
  const std::string &file() const { return file_; }
  int line() const { return line_; }
  // The message without the file ("line <n>: ...").
  const std::string &where_and_what() const { return where_and_what_; }
  // The message alone.
  const std::string &message() const { return message_; }

private:
  std::string file_;
  int line_;
  std::string where_and_what_;
  std::string message_;
};

// `field` in double quotes, its quotes doubled (always quoted: free text).
std::string quoted(std::string_view field);
// `field` as it is, or quoted() when it holds a comma, a quote or a line break.
std::string field(std::string_view field);
// The fields of one line, each through field(), separated by commas (no line end).
std::string join(const std::vector<std::string> &fields);
// The header line of `columns` (no line end).
std::string header(const std::vector<std::string_view> &columns);

// The fields of one line (no line end); quoted fields unquoted. Throws Error for a
// quote that is not closed or text after a closing quote.
std::vector<std::string> split(std::string_view line, const std::string &file, int line_number);

struct Row {
  int line;                        // in the file, the header is line 1
  std::vector<std::string> fields; // as many as the columns
};

struct Table {
  std::vector<std::string> columns; // the header's names, unique and non-empty
  std::vector<Row> rows;            // each with as many fields as there are columns
};

// A file with any header: its column names (spaces, tabs and carriage returns around a
// name are not part of it) and its data rows; empty lines are skipped. Throws Error for
// a file that cannot be read (line 0), an empty file, an empty or repeated name, or a
// row with another number of fields.
Table read_table(const std::filesystem::path &path);

// The data rows of `path`, whose header must be `columns` exactly and whose every row has
// as many fields; empty lines are skipped. Throws Error (line 0 if the file cannot be
// read).
std::vector<Row> read(const std::filesystem::path &path,
                      const std::vector<std::string_view> &columns);

} // namespace ifom::csv
