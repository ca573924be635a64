#include "sweep_shards.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "commands.hpp"
#include "gyrorig/dataset/verify.hpp"
#include "gyrorig/io/manifest.hpp"
#include "gyrorig/io/sha256.hpp"
#include "sweep_stage.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;

std::string record_misfit(const sweep::CaseResult& c, const sweep::SweepPlan& plan) {
  const sweep::CaseId id = plan.case_id(c.id.index);
  if (id.point != c.id.point || id.seed != c.id.seed) {
    return fmt::format("case {} is point {} seed {} of the sweep, not point {} seed {}", c.id.index,
                       id.point, id.seed, c.id.point, c.id.seed);
  }
  if (c.status != "ok" && c.status != "failed" && c.status != "error")
    return "case " + std::to_string(c.id.index) + ": unknown status '" + c.status + "'";
  const auto& channels = plan.spec().channels;
  for (const auto& ch : c.channels) {
    if (std::find(channels.begin(), channels.end(), ch.channel) == channels.end()) {
      return "case " + std::to_string(c.id.index) + ": channel '" + ch.channel +
             "' is not one the sweep calibrates";
    }
  }
  return {};
}

std::map<std::size_t, sweep::CaseResult> kept_cases(sweep::JournalContents journal,
                                                    const fs::path& journal_path,
                                                    const sweep::SweepPlan& plan,
                                                    bool retry_failed) {
  for (const auto& why : journal.dropped)
    fmt::print(stderr, "gyrorig: {}; the line is dropped and its case runs again\n", why);
  std::map<std::size_t, sweep::CaseResult> done;
  for (auto& c : journal.cases) {
    if (const std::string why = record_misfit(c, plan); !why.empty()) {
      fmt::print(stderr, "gyrorig: {}: {}; the record is dropped and the case runs again\n",
                 journal_path.string(), why);
      continue;
    }
    if (retry_failed && c.status != "ok") continue;
    done.emplace(c.id.index, std::move(c));
  }
  return done;
}

std::string verified_shard_cases(const fs::path& dir) {
  const fs::path cases = dir / kSweepCases;
  const auto manifest = io::read_manifest(dir);
  if (!manifest) {
    throw InputError((dir / "manifest.json").string() +
                     ": not found; a shard folder is one `gyrorig sweep --shard` published");
  }
  const io::ManifestRun* run = manifest->run_of(kSweepCases);
  if (!run || run->command != "sweep") {
    throw InputError((dir / "manifest.json").string() + ": lists no " + kSweepCases +
                     " of a sweep run (not a sweep shard folder)");
  }
  const dataset::VerifyReport report = dataset::verify_folder(dir);
  if (!report.ok()) {
    throw InputError((dir / report.problems.front()).string() +
                     " (the shard was changed since it was published)");
  }
  std::ifstream in(cases, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  if (!in || io::sha256_hex(text.str()) != run->file(kSweepCases)->sha256)
    throw InputError(cases.string() + ": changed while it was read");
  return text.str();
}

Shards read_shards(const std::vector<fs::path>& dirs) {
  if (dirs.empty()) throw InputError("gyrorig sweep merge: give the shard folders to join");
  Shards s;
  std::vector<bool> seen;
  for (const auto& d : dirs) {
    io::require_complete_folder(d, "shard folder");
    const std::string name = (d / kSweepCases).string();
    const auto j =
        sweep::parse_case_journal(verified_shard_cases(d), name, sweep::JournalRead::kPublished);
    if (seen.empty()) {
      s.header = j.header;
      s.cases.resize(j.header.cases);
      seen.assign(j.header.cases, false);
    } else if (j.header.sweep_sha256 != s.header.sweep_sha256 || j.header.cases != s.header.cases) {
      throw InputError(name + ": a shard of another sweep than " +
                       (dirs.front() / kSweepCases).string());
    }
    for (const auto& c : j.cases) {
      if (seen[c.id.index])
        throw InputError(name + ": case " + std::to_string(c.id.index) + " is in two shards");
      seen[c.id.index] = true;
      s.cases[c.id.index] = c;
    }
  }
  const auto missing = std::count(seen.begin(), seen.end(), false);
  if (missing > 0) {
    const auto first = std::find(seen.begin(), seen.end(), false) - seen.begin();
    throw InputError(
        fmt::format("gyrorig sweep merge: {} of {} cases are in no shard (the "
                    "first: case {}); run the missing shards first",
                    missing, seen.size(), first));
  }
  return s;
}

}  // namespace gyrorig::app
