#pragma once
// What `gyrorig sweep` reads back from earlier runs, each record checked before it is trusted:
// the finished cases of a resume journal (a line that fails its CRC or does not fit the sweep
// is dropped, named, and its case runs again) and the shard folders `sweep merge` joins (each
// checked against its manifest.json first: every file's size and sha256).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "gyrorig/sweep/case_journal.hpp"
#include "gyrorig/sweep/engine.hpp"

namespace gyrorig::app {

// Empty when `c` can be a record of case c.id.index of `plan`; otherwise why not (the point
// or seed differ, a channel the sweep does not calibrate, an unknown status).
std::string record_misfit(const sweep::CaseResult& c, const sweep::SweepPlan& plan);

// The journal's cases worth keeping, by index (with `retry_failed`, the ok ones only). Each
// record dropped is printed to stderr as "FILE:LINE: why; case runs again".
std::map<std::size_t, sweep::CaseResult> kept_cases(sweep::JournalContents journal,
                                                    const std::filesystem::path& journal_path,
                                                    const sweep::SweepPlan& plan,
                                                    bool retry_failed);

struct Shards {
  sweep::JournalHeader header;
  std::vector<sweep::CaseResult> cases;  // by index, every case of the sweep
};

// DIR/cases.jsonl's text, once DIR is shown to be a shard as published: it has a
// manifest.json that lists cases.jsonl under a sweep run, every file listed has its size and
// sha256, and the text read is the text hashed. core::InputError naming the file otherwise.
std::string verified_shard_cases(const std::filesystem::path& dir);

// The shards' cases (each folder verified_shard_cases), checked: one sweep, each case once,
// none missing.
Shards read_shards(const std::vector<std::filesystem::path>& dirs);

}  // namespace gyrorig::app
