#pragma once
// The name and version every gyrorig file carries in its "format" key. A reader refuses a
// file of another format; a change to a file's layout bumps its version here, once.
namespace gyrorig::io {

inline constexpr const char* kRecordingFormat = "gyrorig-recording/1";
inline constexpr const char* kTruthFormat = "gyrorig-truth/1";
inline constexpr const char* kCalibrationFormat = "gyrorig-calibration/1";
inline constexpr const char* kRunSummaryFormat = "gyrorig-run-summary/1";
inline constexpr const char* kManifestFormat = "gyrorig-manifest/1";

// The files of a trial's folder (docs/formats.md).
inline constexpr const char* kRecordingCsv = "recording.csv";
inline constexpr const char* kRecordingJson = "recording.json";
// recording.csv's integer columns of the encoder's counter, when the scene has one.
inline constexpr const char* kEncoderCountsColumn = "encoder_counts";
inline constexpr const char* kEncoderOverspeedColumn = "encoder_overspeed";
inline constexpr const char* kPotStaticCsv = "pot_static.csv";
// The accelerometer's six-position pre-calibration, when the scene records the accelerometer
// at the static holds (sensors.pot_static.accelerometer).
inline constexpr const char* kAccelSixPositionCsv = "accel_six_position.csv";
inline constexpr const char* kTruthCsv = "truth.csv";
inline constexpr const char* kTruthJson = "truth.json";
inline constexpr const char* kSceneYaml = "scene.yaml";
inline constexpr const char* kCalibrationJson = "calibration.json";
inline constexpr const char* kCameraJson = "camera.json";
inline constexpr const char* kFramesCsv = "frames.csv";
inline constexpr const char* kFramesTruthCsv = "frames_truth.csv";
inline constexpr const char* kRunSummaryJson = "summary.json";

// Every output folder (io/output_folder.hpp): the files its runs published, and the marker of
// a publish under way (present only if one was interrupted).
inline constexpr const char* kManifestJson = "manifest.json";
inline constexpr const char* kPublishingMarker = ".gyrorig-publishing";

}  // namespace gyrorig::io
