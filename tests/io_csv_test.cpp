// The CSV reader's layouts (io/csv.hpp): a logger's whitespace-separated text, a file without a
// header whose columns are asked for by position, and the refusals a position brings (beyond
// the line, ambiguous with a header's name, a name where there is no header).
#include "gyrorig/io/csv.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "gyrorig/core/error.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

std::string error_of(const std::filesystem::path& f, const std::vector<ColumnRequest>& req,
                     const CsvLayout& layout) {
  try {
    read_csv(f, req, layout);
  } catch (const core::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Csv, ColumnPositionsAreHashAndAWholeNumber) {
  EXPECT_EQ(column_position("#1"), 1);
  EXPECT_EQ(column_position("#42"), 42);
  for (const char* not_one : {"#", "#0", "#-1", "#1a", "1", "t_s", "#99999", "# 3"}) {
    EXPECT_FALSE(column_position(not_one)) << not_one;
  }
}

// The same numbers written three ways read the same: comma with a header, whitespace (runs
// of spaces and tabs, padding at both ends) with a header, and whitespace without one.
TEST(Csv, WhitespaceAndHeaderlessFilesReadAsTheCommaFileDoes) {
  const testing::TempDir dir("io_csv");
  const auto comma = dir.path() / "a.csv", spaced = dir.path() / "b.txt",
             bare = dir.path() / "c.dat";
  std::ofstream(comma) << "t_s,gyro_V,pot_V\n0.000,1.5,2.25\n0.005,1.75,-2.5\n";
  std::ofstream(spaced) << "# logger v2\n  t_s \t gyro_V   pot_V\n0.000\t1.5  2.25\n"
                        << "\n0.005 1.75\t\t-2.5  \r\n";
  std::ofstream(bare) << "0.000 1.5 2.25\n# a note\n0.005 1.75 -2.5\n";
  const CsvColumns a = read_csv(comma, {{"pot_V", ""}, {"t_s", ""}});
  const CsvColumns b = read_csv(spaced, {{"pot_V", ""}, {"#1", ""}}, {true, true});
  const CsvColumns c = read_csv(bare, {{"#3", ""}, {"#1", ""}}, {true, false});
  for (const CsvColumns* x : {&b, &c}) {
    ASSERT_EQ(x->columns.size(), 2u);
    EXPECT_EQ(x->columns[0], a.columns[0]);
    EXPECT_EQ(x->columns[1], a.columns[1]);
  }
  EXPECT_EQ(b.line, (std::vector<long>{3, 5}));
  EXPECT_EQ(c.line, (std::vector<long>{1, 3}));
  EXPECT_TRUE(c.header.empty());
}

TEST(Csv, APositionIsRefusedBeyondTheLineOrBesideAHeadersOwnName) {
  const testing::TempDir dir("io_csv");
  const auto f = dir.path() / "a.txt";
  std::ofstream(f) << "0 1 2\n0.1 1 2\n";
  const std::string beyond = error_of(f, {{"#4", "give --gyro NAME=#N"}}, {true, false});
  EXPECT_EQ(beyond, f.string() +
                        ":1: column #4 asked for, but the line has 3 fields; give "
                        "--gyro NAME=#N");
  const std::string named = error_of(f, {{"t_s", ""}}, {true, false});
  EXPECT_NE(named.find("no header line to find column 't_s' by"), std::string::npos) << named;
  std::ofstream(f) << "t_s,#2\n0,1\n";
  const std::string both = error_of(f, {{"#2", ""}}, {});
  EXPECT_NE(both.find("the header names a column '#2' too"), std::string::npos) << both;
  // A line of another length is named against the first line when there is no header.
  std::ofstream(f) << "0 1 2\n0.1 1\n";
  const std::string ragged = error_of(f, {{"#1", ""}}, {true, false});
  EXPECT_EQ(ragged, f.string() +
                        " line 2: 2 fields where the first line has 3; repair or "
                        "delete the line");
  std::ofstream(f) << "# nothing\n";
  EXPECT_EQ(error_of(f, {{"#1", ""}}, {true, false}), f.string() + ": empty file (no data)");
}

}  // namespace
}  // namespace gyrorig::io
