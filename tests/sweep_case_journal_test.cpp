// The journal a killed sweep leaves: whole lines are kept, a partial last line is dropped,
// anything else malformed is refused with its line, and appending continues after the cut.
#include "gyrorig/sweep/case_journal.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "gyrorig/core/error.hpp"
#include "gyrorig/sweep/case_record.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::sweep {
namespace {

namespace fs = std::filesystem;

const JournalHeader kHeader{std::string(64, 'a'), "/x/s.yaml", 10, ""};

CaseResult case_n(std::size_t k) {
  CaseResult c;
  c.id = {k, k / 2, k % 2};
  c.status = k == 3 ? "failed" : "ok";
  c.reason = k == 3 ? "no swing" : "";
  c.zeta = 0.01 * static_cast<double>(k);
  return c;
}

TEST(CaseJournal, KeepsWholeLinesAndDropsAPartialLastOne) {
  const testing::TempDir tmp("journal");
  const fs::path p = tmp.path() / "j.jsonl";
  {
    CaseJournal j(p, kHeader, false);
    for (std::size_t k : {4, 0, 3}) j.append(case_n(k));
  }
  std::ofstream(p, std::ios::app) << case_record(case_n(5)).substr(0, 20);  // killed mid-line
  auto back = read_case_journal(p);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->header.sweep_sha256, kHeader.sweep_sha256);
  EXPECT_EQ(back->header.cases, 10u);
  ASSERT_EQ(back->cases.size(), 3u);
  EXPECT_EQ(back->cases[0].id.index, 4u);
  EXPECT_EQ(back->cases[2].status, "failed");
  {
    CaseJournal j(p, kHeader, true);  // resumes: the partial line is cut off first
    j.append(case_n(5));
  }
  back = read_case_journal(p);
  ASSERT_EQ(back->cases.size(), 4u);
  EXPECT_EQ(back->cases[3].id.index, 5u);
  EXPECT_FALSE(read_case_journal(tmp.path() / "none").has_value());
}

TEST(CaseJournal, RefusesAnotherFormatATwiceWrittenCaseAndACaseOutsideTheSweep) {
  const testing::TempDir tmp("journal_bad");
  const fs::path p = tmp.path() / "j.jsonl";
  testing::write_text(p, "{\"format\": \"other/1\"}\n");
  EXPECT_THROW(read_case_journal(p), core::InputError);
  testing::write_text(p, "");
  EXPECT_THROW(read_case_journal(p), core::InputError);
  const std::string head = journal_header_line(kHeader) + "\n";
  testing::write_text(p, head + case_record(case_n(1)) + "\n" + case_record(case_n(1)) + "\n");
  EXPECT_THROW(read_case_journal(p), core::InputError);
  testing::write_text(p, head + case_record(case_n(12)) + "\n");  // the sweep has 10 cases
  EXPECT_THROW(read_case_journal(p), core::InputError);
  testing::write_text(p, head + "garbage\n" + case_record(case_n(1)) + "\n");
  try {
    read_case_journal(p);
    FAIL() << "a malformed middle line was read";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("j.jsonl:2"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrorig::sweep
