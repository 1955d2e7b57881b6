// Reading the ATS's records (ifom/common/operation_records.hpp) inside the report:
// defined in operation.cpp, used by operation.cpp, service.cpp and faults.cpp.
#pragma once

#include "ifom/common/csv.hpp"

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace ifom::report {

// The data rows of one record whose header must be `columns`; a malformed file is bad
// input (InputError naming the file and line).
std::vector<csv::Row> read_records(const std::filesystem::path &path,
                                   const std::vector<std::string_view> &columns);
// A record's number field; InputError naming the file and line if it is not a number.
double record_number(const std::string &text, const std::string &file, int line);

} // namespace ifom::report
