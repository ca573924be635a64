#pragma once
// What `gyrorig run` on the paper scenes promises on any x86-64 machine (docs/reliability.md,
// "Across machines"), checked against tests/data: every file listed in
// run_paper_sha256_5a5247c.txt is written, nothing else; the files marked "(by value)" there
// are compared by value, every other one by its sha256.
// - truth.csv: every 20th row in tests/data/run_paper/truth_every_20th_row.csv, each number
//   within 1e-9 of its magnitude plus 1e-12 of its unit. glibc picks sin, cos, exp, log and
//   pow by the CPU at run time (FMA or not); they differ in the last bit on some arguments,
//   and Simbody's trajectory carries that to about 1e-14 relative, which flips the 10th
//   printed digit of a few values (18 of 155 160 on the paper rig under an emulated CPU
//   without FMA). 1e-9 is one unit of that digit; 1e-12 covers the rounding-noise columns
//   (imu_wx near 1e-15).
// - truth.json: against tests/data/run_paper/<scene>_truth.json (without "scene_file"), every
//   string and key as recorded, every number within 1e-12 of its magnitude plus 1e-15. Its
//   full-precision numbers from the trajectory (stop_t_s, the model-against-Simbody errors)
//   carry the same last-bit differences: under an emulated CPU without FMA they move by 3e-16
//   of their value.
// - frames/*.png and contact_sheet.png: test::same_frame against tests/data/run_paper/ (the
//   renderer compiles its shaders for the CPU it runs on).
// The two paper scenes are one rig and one camera with two boards, so both scenes' truth and
// frames are compared with one set of reference files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gyrorig/io/sha256.hpp"
#include "gyrorig/renders_gl/png.hpp"
#include "image_difference.hpp"

namespace gyrorig::test {

namespace fs = std::filesystem;

struct Recorded {
  std::string sha256;
  bool by_value = false;
};

inline fs::path run_paper_data() { return fs::path(GYRORIG_TEST_DATA_DIR); }

// path -> recorded hash, as sha256sum prints them; a note in brackets may follow the path.
inline std::map<std::string, Recorded> recorded_run_paper() {
  std::ifstream in(run_paper_data() / "run_paper_sha256_5a5247c.txt");
  std::map<std::string, Recorded> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto gap = line.find("  ");
    std::string path = line.substr(gap + 2);
    const auto note = path.find(" (");
    const bool by_value =
        note != std::string::npos && path.find("(by value", note) != std::string::npos;
    if (note != std::string::npos) path.resize(note);
    out[path] = {line.substr(0, gap), by_value};
  }
  return out;
}

inline std::vector<std::vector<double>> csv_numbers(const fs::path& p, std::size_t every) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);  // the header
  std::vector<std::vector<double>> rows;
  for (std::size_t k = 0; std::getline(in, line); ++k) {
    if (k % every != 0) continue;
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) row.push_back(std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

inline void expect_truth_close(const fs::path& truth_csv) {
  const auto want = csv_numbers(run_paper_data() / "run_paper/truth_every_20th_row.csv", 1);
  const auto got = csv_numbers(truth_csv, 20);
  ASSERT_EQ(got.size(), want.size()) << truth_csv;
  int off = 0;
  for (std::size_t r = 0; r < want.size(); ++r) {
    ASSERT_EQ(got[r].size(), want[r].size()) << truth_csv << " row " << 20 * r + 2;
    for (std::size_t c = 0; c < want[r].size(); ++c) {
      const double tol = 1e-9 * std::abs(want[r][c]) + 1e-12;
      if (std::abs(got[r][c] - want[r][c]) > tol && ++off <= 5) {
        ADD_FAILURE() << truth_csv << " line " << 20 * r + 2 << " column " << c + 1 << ": "
                      << got[r][c] << " against " << want[r][c];
      }
    }
  }
  EXPECT_EQ(off, 0) << truth_csv << ": numbers off";
}

// Equal but for numbers, which may differ by the last bits of the CPU's libm (see the top).
inline void expect_json_close(const nlohmann::json& got, const nlohmann::json& want,
                              const std::string& where, int& off) {
  if (want.is_number() && got.is_number()) {
    const double g = got.get<double>(), w = want.get<double>();
    if (!(std::abs(g - w) <= 1e-12 * std::abs(w) + 1e-15) && ++off <= 5) {
      ADD_FAILURE() << where << ": " << g << " against " << w;
    }
  } else if (want.is_object() && got.is_object() && got.size() == want.size()) {
    for (auto it = want.begin(); it != want.end(); ++it) {
      if (!got.contains(it.key())) {
        if (++off <= 5) ADD_FAILURE() << where << "." << it.key() << " is missing";
      } else {
        expect_json_close(got.at(it.key()), *it, where + "." + it.key(), off);
      }
    }
  } else if (want.is_array() && got.is_array() && got.size() == want.size()) {
    for (std::size_t i = 0; i < want.size(); ++i) {
      expect_json_close(got.at(i), want.at(i), where + "[" + std::to_string(i) + "]", off);
    }
  } else if (got != want && ++off <= 5) {
    ADD_FAILURE() << where << ": " << got.dump() << " against " << want.dump();
  }
}

inline void expect_truth_json_close(const fs::path& truth_json, const fs::path& reference) {
  std::ifstream g(truth_json), w(reference);
  nlohmann::json got = nlohmann::json::parse(g), want = nlohmann::json::parse(w);
  got.erase("scene_file");
  int off = 0;
  expect_json_close(got, want, truth_json.string(), off);
  EXPECT_EQ(off, 0) << truth_json << ": values off";
}

inline void expect_same_frame(const fs::path& png, const fs::path& reference) {
  const renders::RgbImage got = renders::read_png(png), want = renders::read_png(reference);
  ASSERT_EQ(got.width, want.width) << png;
  ASSERT_EQ(got.height, want.height) << png;
  const ImageDifference d = image_difference(got, want);
  EXPECT_TRUE(same_frame(d)) << png << ": mean " << d.mean_abs << ", far " << d.fraction_far;
}

// `hashes`: path -> sha256 of what the run wrote (truth.json without its "scene_file" line).
inline void expect_run_paper_promise(const fs::path& dir,
                                     const std::map<std::string, std::string>& hashes) {
  const auto expected = recorded_run_paper();
  ASSERT_EQ(expected.size(), 71u);
  for (const auto& [path, rec] : expected) {
    ASSERT_TRUE(hashes.count(path)) << path << " was not written";
    if (!rec.by_value) {
      EXPECT_EQ(hashes.at(path), rec.sha256) << path;
    } else if (fs::path(path).extension() == ".csv") {
      expect_truth_close(dir / path);
    } else if (fs::path(path).extension() == ".json") {
      // ./<scene>/truth.json
      const std::string scene = path.substr(2, path.find('/', 2) - 2);
      expect_truth_json_close(dir / path, run_paper_data() / "run_paper" / (scene + "_truth.json"));
    } else {
      // ./<scene>/frames/frame_N.png or ./<scene>/contact_sheet.png
      const std::string in_scene = path.substr(path.find('/', 2) + 1);
      expect_same_frame(dir / path, run_paper_data() / "run_paper" / in_scene);
    }
  }
  for (const auto& [path, hash] : hashes) EXPECT_TRUE(expected.count(path)) << path << " is new";
}

}  // namespace gyrorig::test
