#pragma once
// What each command's output folder records about its inputs (io/output_folder.hpp), and
// the check that the frames calibrate --camera uses belong to the recording beside them.
#include <filesystem>
#include <string>
#include <vector>

#include "gyrorig/io/output_folder.hpp"
#include "gyrorig/scene/scene.hpp"

namespace gyrorig::app {

// The scene's identity as a run's inputs: <prefix>scene_sha256 (the resolved scene) and
// <prefix>physics_sha256 (its rig: and trial: alone, which the motion depends on).
void add_scene_inputs(io::OutputFolder& out, const scene::Scene& scene,
                      const std::string& prefix = "");

// The sha256 of each file read, named by its file name.
void add_file_inputs(io::OutputFolder& out, const std::vector<std::filesystem::path>& files);

// What `gyrorig render` supersedes: with the scene of the folder's last simulation, only the
// calibration (its camera fit used the old frames); with another scene, everything (a
// recording of another trial must not stay beside these frames).
std::vector<std::string> render_supersedes(const std::optional<io::Manifest>& previous,
                                           const scene::Scene& scene);

// calibrate --camera: refuses (InputError) frames that gyrorig published for another trial
// than the recording, or files changed since they were published. A folder without a
// manifest (a lab's own files) cannot be checked: returns a note saying so, else "".
std::string check_frames_match_recording(const std::filesystem::path& dir);

}  // namespace gyrorig::app
