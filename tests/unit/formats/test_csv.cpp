// The CSV module: quoting and escaping, header checks, line numbers in errors.
#include "ifom/common/csv.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;

fs::path write_file(const std::string &name, const std::string &text) {
  const fs::path path =
      fs::temp_directory_path() / ("ifom_csv_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

TEST(Csv, QuotedFieldsDoubleTheirQuotesAndSplitBack) {
  EXPECT_EQ(ifom::csv::quoted("say \"hi\""), "\"say \"\"hi\"\"\"");
  EXPECT_EQ(ifom::csv::field("plain"), "plain");
  EXPECT_EQ(ifom::csv::field("a,b"), "\"a,b\"");
  const std::string line = ifom::csv::join({"1.5", "a,b", "say \"hi\"", ""});
  EXPECT_EQ(line, "1.5,\"a,b\",\"say \"\"hi\"\"\",");
  const auto fields = ifom::csv::split(line, "f.csv", 2);
  ASSERT_EQ(fields.size(), 4u);
  EXPECT_EQ(fields[1], "a,b");
  EXPECT_EQ(fields[2], "say \"hi\"");
  EXPECT_EQ(fields[3], "");
}

TEST(Csv, AnUnclosedQuoteNamesFileAndLine) {
  try {
    ifom::csv::split("1,\"open", "f.csv", 7);
    FAIL() << "no error";
  } catch (const ifom::csv::Error &error) {
    EXPECT_EQ(std::string(error.what()), "f.csv: line 7: a quoted field is not closed");
    EXPECT_EQ(error.line(), 7);
  }
  EXPECT_THROW(ifom::csv::split("\"a\"b,c", "f.csv", 2), ifom::csv::Error);
}

TEST(Csv, ReadChecksTheHeaderAndTheFieldsPerRow) {
  const auto good = write_file("good.csv", "time_s,reason\n0.5,\"a, b\"\n\n1.0,c\n");
  const auto rows = ifom::csv::read(good, {"time_s", "reason"});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].line, 2);
  EXPECT_EQ(rows[0].fields[1], "a, b");
  EXPECT_EQ(rows[1].line, 4); // the empty line is skipped but counted

  const auto bad_header = write_file("bad_header.csv", "time,reason\n0.5,x\n");
  try {
    ifom::csv::read(bad_header, {"time_s", "reason"});
    FAIL() << "no error";
  } catch (const ifom::csv::Error &error) {
    EXPECT_EQ(error.line(), 1);
    EXPECT_EQ(error.where_and_what(), "line 1: expected the header 'time_s,reason'");
  }
  const auto short_row = write_file("short_row.csv", "time_s,reason\n0.5,x\n1.0\n");
  try {
    ifom::csv::read(short_row, {"time_s", "reason"});
    FAIL() << "no error";
  } catch (const ifom::csv::Error &error) {
    EXPECT_EQ(error.line(), 3);
    EXPECT_NE(std::string(error.what()).find(short_row.string() + ": line 3: expected 2 fields"),
              std::string::npos)
        << error.what();
  }
  fs::remove(good);
  fs::remove(bad_header);
  fs::remove(short_row);
}

} // namespace
