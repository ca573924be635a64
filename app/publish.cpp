#include "publish.hpp"

#include "gyrorig/core/error.hpp"
#include "gyrorig/io/formats.hpp"
#include "gyrorig/io/sha256.hpp"

namespace gyrorig::app {

namespace fs = std::filesystem;
using core::InputError;

void add_scene_inputs(io::OutputFolder& out, const scene::Scene& scene, const std::string& prefix) {
  out.add_input(prefix + "scene_sha256", io::sha256_hex(scene.resolved_yaml));
  out.add_input(prefix + "physics_sha256", io::sha256_hex(scene.physics_key));
}

void add_file_inputs(io::OutputFolder& out, const std::vector<fs::path>& files) {
  for (const auto& f : files) out.add_input(f.filename().string(), io::sha256_file(f));
}

std::vector<std::string> render_supersedes(const std::optional<io::Manifest>& previous,
                                           const scene::Scene& scene) {
  if (previous) {
    const io::ManifestRun* sim = previous->run_of(io::kRecordingCsv);
    const std::string* had = sim ? sim->input("scene_sha256") : nullptr;
    if (sim && (!had || *had != io::sha256_hex(scene.resolved_yaml))) return {"*"};
  }
  return {"calibrate"};
}

namespace {

// The manifest listing DIR's files: DIR's own, or the one `gyrorig run` writes above its scene
// folders (then the paths carry the scene folder's name as a prefix).
struct Located {
  io::Manifest manifest;
  std::string prefix;
};

bool lists_trial(const io::Manifest& m, const std::string& prefix) {
  return m.run_of(prefix + io::kRecordingCsv) || m.run_of(prefix + io::kCameraJson);
}

// A calibrate run into a scene folder of `gyrorig run` gives it a manifest of its own that
// lists neither the recording nor the frames: then the one above is the one to ask.
std::optional<Located> locate(const fs::path& dir) {
  if (auto m = io::read_manifest(dir); m && lists_trial(*m, "")) return Located{std::move(*m), ""};
  std::error_code ec;
  const fs::path abs = fs::weakly_canonical(fs::absolute(dir, ec), ec);
  if (ec || !abs.has_parent_path() || abs.parent_path() == abs) return std::nullopt;
  auto m = io::read_manifest(abs.parent_path());
  const std::string prefix = abs.filename().string() + "/";
  if (!m || !lists_trial(*m, prefix)) return std::nullopt;
  return Located{std::move(*m), prefix};
}

void require_unchanged(const fs::path& dir, const std::string& prefix, const io::ManifestRun& run,
                       const std::string& path) {
  const io::ManifestFile* f = run.file(prefix + path);
  if (!f) return;
  const fs::path p = dir / path;
  std::error_code ec;
  if (!fs::is_regular_file(p, ec) || io::sha256_file(p) != f->sha256) {
    throw InputError(p.string() + " is not the file gyrorig published here (" +
                     std::string(io::kManifestJson) +
                     " says otherwise): it was changed or replaced, so it cannot be tied to "
                     "the recording");
  }
}

}  // namespace

std::string check_frames_match_recording(const fs::path& dir) {
  const std::string unchecked =
      "note: " + dir.string() +
      " has no gyrorig manifest of its recording and frames: nothing shows that the frames "
      "are of the recorded trial";
  const auto loc = locate(dir);
  if (!loc) return unchecked;
  const std::string& px = loc->prefix;
  const io::ManifestRun* rec = loc->manifest.run_of(px + io::kRecordingCsv);
  const io::ManifestRun* cam = loc->manifest.run_of(px + io::kCameraJson);
  if (!rec && !cam) return unchecked;
  if (!rec || !cam) {
    throw InputError((dir / (rec ? io::kCameraJson : io::kRecordingCsv)).string() +
                     " was not published by gyrorig with the folder's " +
                     (rec ? io::kRecordingCsv : io::kCameraJson) +
                     ", so the frames may be of another trial; render them with "
                     "`gyrorig simulate --frames` or `gyrorig render` on this folder's scene");
  }
  require_unchanged(dir, px, *rec, io::kRecordingCsv);
  for (const auto& f : cam->files) {
    if (f.path.rfind(px, 0) != 0) continue;
    const std::string rel = f.path.substr(px.size());
    if (rel == io::kCameraJson || rel == io::kFramesCsv || rel.rfind("frames/", 0) == 0)
      require_unchanged(dir, px, *cam, rel);
  }
  if (rec == cam) return "";
  const std::string* a = rec->input(px + "physics_sha256");
  const std::string* b = cam->input(px + "physics_sha256");
  if (!a || !b || *a != *b) {
    throw InputError(dir.string() + ": the frames are of another trial than the recording (" +
                     cam->command + " rendered physics " + (b ? b->substr(0, 12) : "?") + "..., " +
                     rec->command + " recorded physics " + (a ? a->substr(0, 12) : "?") +
                     "...); render the frames from the recording's scene.yaml");
  }
  return "";
}

}  // namespace gyrorig::app
