#include "gyrorig/io/manifest.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/file_name.hpp"
#include "gyrorig/io/formats.hpp"
#include "json_read.hpp"

namespace gyrorig::io {

using core::InputError;
using nlohmann::json;
namespace fs = std::filesystem;

const std::string* ManifestRun::input(const std::string& name) const {
  for (const auto& [k, v] : inputs)
    if (k == name) return &v;
  return nullptr;
}

const ManifestFile* ManifestRun::file(const std::string& path) const {
  for (const auto& f : files)
    if (f.path == path) return &f;
  return nullptr;
}

const ManifestRun* Manifest::run_of(const std::string& path) const {
  for (const auto& r : runs)
    if (r.file(path)) return &r;
  return nullptr;
}

std::string manifest_json(const Manifest& m) {
  json runs = json::array();
  for (const auto& r : m.runs) {
    json inputs = json::object();
    for (const auto& [k, v] : r.inputs) inputs[k] = v;
    json files = json::array();
    for (const auto& f : r.files)
      files.push_back({{"path", f.path}, {"bytes", f.bytes}, {"sha256", f.sha256}});
    runs.push_back({{"command", r.command}, {"inputs", inputs}, {"files", files}});
  }
  const json j = {
      {"format", kManifestFormat}, {"gyrorig_version", m.gyrorig_version}, {"runs", runs}};
  return j.dump(2) + "\n";
}

namespace {

// A listed path is only ever removed or replaced inside its folder: every part must be a
// plain file name, so a hostile manifest cannot point outside.
std::string checked_path(const json& j, const std::string& where) {
  if (!j.is_string()) throw InputError(where + ": must be a string");
  const std::string p = j.get<std::string>();
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = p.find('/', start);
    const std::string part = p.substr(start, slash == std::string::npos ? p.npos : slash - start);
    if (const std::string why = core::plain_file_name_problem(part); !why.empty()) {
      throw InputError(where + ": '" + p + "' is not a relative path of plain names: " + why);
    }
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return p;
}

bool is_sha256(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

ManifestFile read_file_entry(const json& j, const std::string& where) {
  detail::check_keys(j, {"path", "bytes", "sha256"}, where);
  ManifestFile f;
  f.path = checked_path(j.value("path", json()), where + ".path");
  if (!j.contains("bytes") || !j["bytes"].is_number_unsigned())
    throw InputError(where + ".bytes: must be a whole number");
  f.bytes = j["bytes"].get<std::uint64_t>();
  if (!j.contains("sha256") || !j["sha256"].is_string() ||
      !is_sha256(j["sha256"].get<std::string>()))
    throw InputError(where + ".sha256: must be 64 lower-case hex digits");
  f.sha256 = j["sha256"].get<std::string>();
  return f;
}

ManifestRun read_run(const json& j, const std::string& where) {
  detail::check_keys(j, {"command", "inputs", "files"}, where);
  ManifestRun r;
  r.command = detail::opt_string(j, "command", where).value_or("");
  if (r.command.empty()) throw InputError(where + ".command: must be a non-empty string");
  if (j.contains("inputs")) {
    if (!j["inputs"].is_object()) throw InputError(where + ".inputs: must be an object");
    for (const auto& [k, v] : j["inputs"].items()) {
      if (!v.is_string()) throw InputError(where + ".inputs." + k + ": must be a string");
      r.inputs.emplace_back(k, v.get<std::string>());
    }
  }
  if (!j.contains("files") || !j["files"].is_array())
    throw InputError(where + ".files: must be a list");
  for (std::size_t i = 0; i < j["files"].size(); ++i)
    r.files.push_back(read_file_entry(j["files"][i], where + ".files[" + std::to_string(i) + "]"));
  return r;
}

}  // namespace

std::optional<Manifest> read_manifest(const fs::path& dir) {
  const fs::path file = dir / kManifestJson;
  std::error_code ec;
  if (!fs::exists(fs::symlink_status(file, ec))) return std::nullopt;
  const json j = detail::parse_json_file(file);
  const std::string where = file.string();
  detail::check_keys(j, {"format", "gyrorig_version", "runs"}, where);
  if (j.value("format", json()) != kManifestFormat) {
    throw InputError(where + ": not a gyrorig manifest (format must be '" +
                     std::string(kManifestFormat) + "'); remove it to reuse the folder");
  }
  Manifest m;
  m.gyrorig_version = detail::opt_string(j, "gyrorig_version", where).value_or("");
  if (!j.contains("runs") || !j["runs"].is_array())
    throw InputError(where + ".runs: must be a list");
  for (std::size_t i = 0; i < j["runs"].size(); ++i)
    m.runs.push_back(read_run(j["runs"][i], where + ".runs[" + std::to_string(i) + "]"));
  return m;
}

bool publish_interrupted(const fs::path& dir) {
  std::error_code ec;
  return fs::exists(fs::symlink_status(dir / kPublishingMarker, ec));
}

void require_complete_folder(const fs::path& dir, const std::string& option) {
  if (publish_interrupted(dir)) {
    throw InputError(option + " " + dir.string() +
                     ": the last gyrorig run into this folder was interrupted while publishing, "
                     "so its files may come from two runs; run that command again");
  }
}

}  // namespace gyrorig::io
