#include "ifom/common/csv.hpp"

#include <algorithm>
#include <fstream>

namespace ifom::csv {
namespace {

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) {
    return {};
  }
  return std::string(text.substr(first, text.find_last_not_of(" \t\r") - first + 1));
}

std::string where(int line) {
  return line > 0 ? "line " + std::to_string(line) + ": " : std::string();
}

} // namespace

Error::Error(std::string file, int line, const std::string &message)
    : std::runtime_error(file + ": " + where(line) + message), file_(std::move(file)), line_(line),
      where_and_what_(where(line) + message), message_(message) {}

std::string quoted(std::string_view field) {
  std::string out = "\"";
  for (const char c : field) {
    out += c;
    if (c == '"') {
      out += '"';
    }
  }
  return out + '"';
}

std::string field(std::string_view text) {
  return text.find_first_of(",\"\r\n") == std::string_view::npos ? std::string(text) : quoted(text);
}

std::string join(const std::vector<std::string> &fields) {
  std::string out;
  for (std::size_t k = 0; k < fields.size(); ++k) {
    out += (k == 0 ? "" : ",") + field(fields[k]);
  }
  return out;
}

std::string header(const std::vector<std::string_view> &columns) {
  std::string out;
  for (std::size_t k = 0; k < columns.size(); ++k) {
    out += (k == 0 ? "" : ",") + field(columns[k]);
  }
  return out;
}

std::vector<std::string> split(std::string_view line, const std::string &file, int line_number) {
  std::vector<std::string> fields;
  std::string current;
  std::size_t k = 0;
  while (true) {
    if (k < line.size() && line[k] == '"') {
      ++k;
      while (true) {
        if (k >= line.size()) {
          throw Error(file, line_number, "a quoted field is not closed");
        }
        if (line[k] == '"') {
          if (k + 1 < line.size() && line[k + 1] == '"') {
            current += '"';
            k += 2;
            continue;
          }
          ++k;
          break;
        }
        current += line[k++];
      }
      if (k < line.size() && line[k] != ',') {
        throw Error(file, line_number,
                    "text after the closing quote of field " + std::to_string(fields.size() + 1));
      }
    } else {
      const std::size_t comma = line.find(',', k);
      const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
      current.assign(line.substr(k, end - k));
      k = end;
    }
    fields.push_back(std::move(current));
    current.clear();
    if (k >= line.size()) {
      return fields;
    }
    ++k; // the comma
  }
}

Table read_table(const std::filesystem::path &path) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) {
    throw Error(file, 0, "cannot be read");
  }
  std::string line;
  if (!std::getline(in, line) || trimmed(line).empty()) {
    throw Error(file, 1, "no header line (the file is empty)");
  }
  Table table;
  for (const auto &name : split(line, file, 1)) {
    table.columns.push_back(trimmed(name));
    const auto &added = table.columns.back();
    if (added.empty()) {
      throw Error(file, 1, "column " + std::to_string(table.columns.size()) + " has no name");
    }
    if (std::count(table.columns.begin(), table.columns.end(), added) > 1) {
      throw Error(file, 1, "duplicate column '" + added + "'");
    }
  }
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (trimmed(line).empty()) {
      continue;
    }
    Row row{number, split(line, file, number)};
    if (row.fields.size() != table.columns.size()) {
      throw Error(file, number,
                  "expected " + std::to_string(table.columns.size()) + " fields, got " +
                      std::to_string(row.fields.size()));
    }
    table.rows.push_back(std::move(row));
  }
  return table;
}

std::vector<Row> read(const std::filesystem::path &path,
                      const std::vector<std::string_view> &columns) {
  Table table = read_table(path);
  if (!std::equal(table.columns.begin(), table.columns.end(), columns.begin(), columns.end())) {
    throw Error(path.string(), 1, "expected the header '" + header(columns) + "'");
  }
  return std::move(table.rows);
}

} // namespace ifom::csv
