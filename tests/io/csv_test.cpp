// CSV output: every number reads back to the same double, and a stream puts its rows on disk in
// whole-row blocks while the run goes on.

#include "sepdyn/io/csv.hpp"

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "sepdyn/common/error.hpp"
#include "sepdyn/io/report.hpp"
#include "sepdyn/io/report_animation.hpp"
#include "sepdyn/sim/paper_cases.hpp"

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
                           123456789.123456789,
                           0.0,
                           3.0,
                           99999.0,
                           100000.0,
                           1e6,
                           2.5};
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
    // to_chars's text, whole numbers too (written from their integer): 1e+05, not 100000
    char text[32];
    EXPECT_EQ(fields[0], std::string(text, std::to_chars(text, text + sizeof text, v).ptr));
    EXPECT_EQ(fields[1], std::string(text, std::to_chars(text, text + sizeof text, -v).ptr));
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
  // a row too few to be handed over at a sample is handed over before the close
  tr.add_row({10.0, 0.5});
  csv.append_new_rows(tr);
  csv.append_remaining_rows(tr);
  // the rows are written on the stream's own thread: on disk soon, before the stream is closed
  for (int wait = 0; wait < 500 && std::filesystem::file_size(path) <= 65536u; ++wait)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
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
  std::string last;
  for (; std::getline(in, line); ++rows) last = line;
  EXPECT_EQ(rows, 10001);
  EXPECT_EQ(last, "10,0.5");
  std::filesystem::remove(path);
}

TEST(Csv, RecordsKeepQuotedCommasQuotesAndLineBreaks) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "sepdyn_csv_records_test.csv").string();
  const std::vector<std::string> fields = {"plain", "a, comma", "a \"quote\"", "two\nlines", ""};
  {
    std::ofstream out(path);
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << csv_quoted(fields[i]);
    out << "\r\n1,2,3,4,5\n";
  }
  const auto records = read_csv_records(path);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0], fields);
  EXPECT_EQ(records[1], (std::vector<std::string>{"1", "2", "3", "4", "5"}));
  std::filesystem::remove(path);
  EXPECT_THROW(read_csv_records(path), InputError);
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

// the report's columns, decoded as the page decodes them
std::vector<double> decoded(const nlohmann::json& column) {
  if (column.contains("constant")) {
    return std::vector<double>(
        column["rows"].get<std::size_t>(),
        column["constant"].is_null() ? NAN : column["constant"].get<double>());
  }
  const std::string text = column["q"];
  std::vector<unsigned char> bytes;
  std::uint32_t bits = 0;
  int count = 0;
  for (const char c : text) {
    if (c == '=') break;
    const auto at =
        std::string_view("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/")
            .find(c);
    bits = (bits << 6) | static_cast<std::uint32_t>(at);
    count += 6;
    if (count >= 8) {
      count -= 8;
      bytes.push_back(static_cast<unsigned char>(bits >> count));
    }
  }
  const double lo = column["min"], hi = column["max"];
  std::vector<double> out;
  for (std::size_t i = 0; i + 1 < bytes.size(); i += 2) {
    const int k = bytes[i] | (bytes[i + 1] << 8);
    out.push_back(k == 65535 ? NAN : lo + (hi - lo) * k / 65534.0);
  }
  return out;
}

// the report's columns: every value to 1 / 65534 of its column's span (far below a pixel),
// non-finite ones as such, a constant column as its value, and a long run cut to
// kMaxPlottedRows rows at a stride, its last row kept
TEST(ReportColumns, SixteenBitLevelsConstantsAndABoundedRowCount) {
  Trajectory tr = two_columns();
  const double values[] = {0.1, 1.0 / 3.0, -2.5e-13, 1e300, NAN, INFINITY, -0.75};
  for (std::size_t i = 0; i < std::size(values); ++i)
    tr.add_row({0.01 * static_cast<double>(i), values[i]});
  const nlohmann::json columns = nlohmann::json::parse(columns_text(tr));
  const std::vector<double> v = decoded(columns["value"]);
  ASSERT_EQ(v.size(), std::size(values));
  EXPECT_EQ(columns["value"]["max"].get<float>(), 3.4e38f) << "beyond float: its largest";
  EXPECT_TRUE(std::isnan(v[4]));
  EXPECT_TRUE(std::isnan(v[5]));
  const std::vector<double> t = decoded(columns["time"]);
  for (std::size_t i = 0; i < t.size(); ++i)
    EXPECT_NEAR(t[i], 0.01 * static_cast<double>(i), 0.06 / 65534.0) << i;

  Trajectory flat = two_columns();
  for (int i = 0; i < 5; ++i) flat.add_row({static_cast<double>(i), 2.5});
  const nlohmann::json constant = nlohmann::json::parse(columns_text(flat))["value"];
  EXPECT_EQ(constant["constant"].get<double>(), 2.5);
  EXPECT_EQ(constant["rows"].get<int>(), 5);

  Trajectory big = two_columns();
  const std::size_t rows = 3 * kMaxPlottedRows + 7;
  for (std::size_t i = 0; i < rows; ++i) big.add_row({static_cast<double>(i), 0.0});
  const std::vector<double> cut = decoded(nlohmann::json::parse(columns_text(big))["time"]);
  EXPECT_LE(cut.size(), kMaxPlottedRows + 1);
  EXPECT_GE(cut.size(), kMaxPlottedRows / 2);
  EXPECT_EQ(cut.back(), static_cast<double>(rows - 1)) << "the last row";
}

// the animation's numbers are the recorded values rounded to their stated places (time to 1e-9
// s, angles to 1e-5 rad, forces to 0.1 N), exactly as the page reads them, and never "-0"
TEST(ReportAnimation, ItsNumbersAreTheRecordedValuesRounded) {
  Scenario s = paper_double_support_case(2);
  s.simulation.end_time = 1.0;
  const SimulationResult r = run(s);
  const std::string text = animation_text(*s.system, r.trajectory);
  EXPECT_EQ(text.find("-0,"), std::string::npos);
  EXPECT_EQ(text.find("-0]"), std::string::npos);
  const nlohmann::json a = nlohmann::json::parse(text);
  const Trajectory& tr = r.trajectory;
  ASSERT_EQ(a["time"].size(), tr.num_rows()) << "101 samples: every one a frame";
  const auto rounded = [](double v, double scale) { return std::round(v * scale) / scale + 0.0; };
  const std::size_t beta = tr.column("beta"), normal = tr.column("foot2.normal");
  for (std::size_t k = 0; k < tr.num_rows(); ++k) {
    EXPECT_EQ(a["time"][k].get<double>(), rounded(tr.at(k, 0), 1e9)) << k;
    EXPECT_EQ(a["base"][k][3].get<double>(), rounded(tr.at(k, beta), 1e5)) << k;
    // foot2's surface is level: its force's vertical component is the normal force
    EXPECT_EQ(a["forces"][k][0][1][1].get<double>(), rounded(tr.at(k, normal), 1e1)) << k;
  }
  EXPECT_GT(a["base"][50][3].get<double>(), 0.0) << "the platform has turned";
}

}  // namespace
}  // namespace sepdyn
