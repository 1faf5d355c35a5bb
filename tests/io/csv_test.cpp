// CSV output: every number reads back to the same double, and a stream puts its rows on disk in
// whole-row blocks while the run goes on.

#include "sepdyn/io/csv.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sepdyn/io/report.hpp"

namespace sepdyn {
namespace {

Trajectory two_columns() {
  Trajectory tr;
  tr.add_column("time", "s");
  tr.add_column("value", "");
  return tr;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

TEST(Csv, EveryNumberReadsBackToTheSameDouble) {
  const double values[] = {0.1,
                           1.0 / 3.0,
                           -2.0 / 7.0,
                           std::nextafter(1.0, 2.0),
                           1e-300,
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           -0.0,
                           314.80000000000024,
                           123456789.123456789};
  Trajectory tr = two_columns();
  for (const double v : values) tr.add_row({v, -v});
  std::ostringstream out;
  write_csv(tr, out);
  std::istringstream in(out.str());
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "time,value");
  for (const double v : values) {
    ASSERT_TRUE(std::getline(in, line));
    const auto fields = split(line);
    ASSERT_EQ(fields.size(), 2u) << line;
    const double a = std::strtod(fields[0].c_str(), nullptr);
    const double b = std::strtod(fields[1].c_str(), nullptr);
    EXPECT_EQ(std::memcmp(&a, &v, sizeof a), 0) << fields[0] << " for " << v;
    const double minus = -v;
    EXPECT_EQ(std::memcmp(&b, &minus, sizeof b), 0) << fields[1];
    EXPECT_LE(fields[0].size(), 24u) << "the shortest form, not 17 digits of noise";
  }
}

TEST(Csv, AStreamWritesWholeRowsToDiskBeforeItIsClosed) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "sepdyn_csv_stream_test.csv").string();
  Trajectory tr = two_columns();
  CsvStream csv(path, tr);
  EXPECT_EQ(std::filesystem::file_size(path), std::string("time,value\n").size())
      << "the header is on disk at once";
  // about 40 bytes a row: 10 000 rows are several 64 kB blocks
  for (int i = 0; i < 10000; ++i) {
    tr.add_row({0.001 * i, std::sin(0.001 * i) / 3.0});
    if (i % 100 == 0) csv.append_new_rows(tr);
  }
  csv.append_new_rows(tr);
  const auto before_close = std::filesystem::file_size(path);
  EXPECT_GT(before_close, 65536u) << "whole blocks are flushed while the run goes on";
  {
    std::ifstream in(path, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(text.back(), '\n') << "a block ends at a row's end";
  }
  csv.close();
  std::ifstream in(path);
  std::string line;
  int rows = -1;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 10000);
  std::filesystem::remove(path);
}

TEST(Csv, AnUnwritableFileIsAnInputErrorNamingIt) {
  Trajectory tr = two_columns();
  try {
    CsvStream csv("/nonexistent-folder/x.csv", tr);
    FAIL() << "no error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-folder/x.csv"), std::string::npos);
  }
}

// the report's columns: every value to float precision (what the plot can show), non-finite
// ones as null, and a long run cut to kMaxPlottedRows rows at a stride, its last row kept
TEST(ReportColumns, FloatPrecisionNullsAndABoundedRowCount) {
  Trajectory tr = two_columns();
  const double values[] = {0.1, 1.0 / 3.0, -2.5e-13, 1e300, NAN, INFINITY};
  for (std::size_t i = 0; i < std::size(values); ++i)
    tr.add_row({0.01 * static_cast<double>(i), values[i]});
  const nlohmann::json columns = nlohmann::json::parse(columns_text(tr));
  ASSERT_EQ(columns["value"].size(), std::size(values));
  for (std::size_t i = 0; i < 3; ++i)
    EXPECT_EQ(columns["value"][i].get<float>(), static_cast<float>(values[i])) << i;
  EXPECT_EQ(columns["value"][3].get<float>(), 3.4e38f) << "beyond float: its largest, not inf";
  EXPECT_TRUE(columns["value"][4].is_null());
  EXPECT_TRUE(columns["value"][5].is_null());

  Trajectory big = two_columns();
  const std::size_t rows = 3 * kMaxPlottedRows + 7;
  for (std::size_t i = 0; i < rows; ++i) big.add_row({static_cast<double>(i), 0.0});
  const nlohmann::json cut = nlohmann::json::parse(columns_text(big));
  EXPECT_LE(cut["time"].size(), kMaxPlottedRows + 1);
  EXPECT_GE(cut["time"].size(), kMaxPlottedRows / 2);
  EXPECT_EQ(cut["time"].back().get<double>(), static_cast<double>(rows - 1)) << "the last row";
}

}  // namespace
}  // namespace sepdyn
