#include "ifom/report/time_series.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

namespace ifom::report {
namespace {

class TimeSeriesCsv : public ::testing::Test {
protected:
  std::filesystem::path write(const std::string &text) {
    const auto *info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           (std::string("ifom_report_") + info->name() + "_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    const auto file = dir_ / "V1.csv";
    std::ofstream(file) << text;
    return file;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(TimeSeriesCsv, ReadsColumnsByNameInAnyOrder) {
  const auto file = write("speed_mps,time_s,extra\n1.5,0.00,7\n2.5,0.01,8\n");
  const auto series = TimeSeries::read_csv(file);
  ASSERT_EQ(series.rows(), 2u);
  EXPECT_DOUBLE_EQ(series.column("time_s")[1], 0.01);
  EXPECT_DOUBLE_EQ(series.column("speed_mps")[0], 1.5);
  EXPECT_TRUE(series.has_column("extra"));
}

TEST_F(TimeSeriesCsv, MissingColumnNamesFileAndColumn) {
  const auto file = write("time_s\n0\n");
  const auto series = TimeSeries::read_csv(file);
  try {
    (void)series.column("speed_mps");
    FAIL() << "expected InputError";
  } catch (const InputError &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("missing column 'speed_mps'"), std::string::npos) << what;
  }
}

TEST_F(TimeSeriesCsv, BadNumberNamesFileLineAndColumn) {
  const auto file = write("time_s,speed_mps\n0,1\n0.01,1.2x\n");
  try {
    (void)TimeSeries::read_csv(file);
    FAIL() << "expected InputError";
  } catch (const InputError &e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file.string()), std::string::npos) << what;
    EXPECT_NE(what.find("line 3, column 'speed_mps'"), std::string::npos) << what;
    EXPECT_NE(what.find("'1.2x'"), std::string::npos) << what;
  }
}

TEST_F(TimeSeriesCsv, EmptyCellIsNotANumber) {
  const auto file = write("time_s,speed_mps\n0,\n");
  EXPECT_THROW((void)TimeSeries::read_csv(file), InputError);
}

TEST_F(TimeSeriesCsv, WrongNumberOfValuesIsAnError) {
  const auto file = write("time_s,speed_mps\n0,1,2\n");
  EXPECT_THROW((void)TimeSeries::read_csv(file), InputError);
}

TEST_F(TimeSeriesCsv, DuplicateColumnIsAnError) {
  const auto file = write("time_s,time_s\n0,1\n");
  EXPECT_THROW((void)TimeSeries::read_csv(file), InputError);
}

TEST_F(TimeSeriesCsv, EmptyFileIsAnError) {
  const auto file = write("");
  EXPECT_THROW((void)TimeSeries::read_csv(file), InputError);
}

TEST_F(TimeSeriesCsv, MissingFileIsAnError) {
  EXPECT_THROW((void)TimeSeries::read_csv("/nonexistent/ifom/V9.csv"), InputError);
}

TEST_F(TimeSeriesCsv, NonFiniteValueIsRejectedOnlyWhereFiniteIsAsked) {
  const auto file = write("time_s,cmd_distance_to_stop_m\n0,inf\n0.01,nan\n");
  const auto series = TimeSeries::read_csv(file);
  EXPECT_NO_THROW((void)series.column("cmd_distance_to_stop_m"));
  try {
    (void)series.finite_column("cmd_distance_to_stop_m");
    FAIL() << "expected InputError";
  } catch (const InputError &e) {
    EXPECT_NE(std::string(e.what()).find("line 2, column 'cmd_distance_to_stop_m'"),
              std::string::npos)
        << e.what();
  }
}

} // namespace
} // namespace ifom::report
