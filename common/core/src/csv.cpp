#include "ifom/common/csv.hpp"

#include <fstream>

namespace ifom::csv {
namespace {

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

std::vector<Row> read(const std::filesystem::path &path,
                      const std::vector<std::string_view> &columns) {
  const std::string file = path.string();
  std::ifstream in(path);
  if (!in) {
    throw Error(file, 0, "cannot be read");
  }
  std::string line;
  const std::string expected = header(columns);
  if (!std::getline(in, line) || line != expected) {
    throw Error(file, 1, "expected the header '" + expected + "'");
  }
  std::vector<Row> rows;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    if (line.empty()) {
      continue;
    }
    Row row{number, split(line, file, number)};
    if (row.fields.size() != columns.size()) {
      throw Error(file, number,
                  "expected " + std::to_string(columns.size()) + " fields, got " +
                      std::to_string(row.fields.size()));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

} // namespace ifom::csv
