// The CSV and JSON readers refuse hostile files early and cheaply (issue 9): a one-line CSV of
// 200 MB is refused at its first 64 KiB, a device by its type, a JSON file over 1 MiB by its
// size; a UTF-8 byte order mark before a header is dropped; a long bad field is echoed cut.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <functional>

#include "gyrorig/core/error.hpp"
#include "gyrorig/core/input_limits.hpp"
#include "gyrorig/io/camera_files.hpp"
#include "gyrorig/io/csv.hpp"
#include "gyrorig/io/mapping_file.hpp"
#include "gyrorig/io/recording_files.hpp"
#include "support/scene_error_of.hpp"

namespace gyrorig::io {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("gyrorig_io_limits_" + std::to_string(::getpid()) + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}

using gyrorig::testing::scene_error_of;

TEST(InputLimits, ALineOverTheLimitIsRefusedWithItsNumber) {
  const std::string longest = "0." + std::string(core::kMaxLineBytes - 2, '0');  // a number
  const fs::path ok = scratch("ok.csv", "a\n" + longest + "\n");
  EXPECT_EQ(read_csv(ok, {{"a", ""}}).columns[0].size(), 1);
  const fs::path bad = scratch("long.csv", "a\n1\n" + longest + "0\n");
  EXPECT_EQ(scene_error_of([&] {
              read_csv(bad, {{"a", ""}});
            }),
            bad.string() +
                ":3: line longer than 64 KiB (docs/formats.md, Limits): is this a CSV "
                "file?");
  fs::remove(ok);
  fs::remove(bad);
}

TEST(InputLimits, DevicesAndOversizedFilesAreRefusedByEveryReader) {
  for (const auto& read : std::vector<std::function<void()>>{
           [] { read_csv("/dev/zero", {}); }, [] { read_recording_json("/dev/zero"); },
           [] { read_mapping_file("/dev/zero"); },
           [] { read_pot_static_csv("/dev/zero", false, 0.0); }}) {
    EXPECT_EQ(scene_error_of(read).rfind("/dev/zero: is not a regular file", 0), 0u)
        << scene_error_of(read);
  }
  const fs::path big = scratch("big.json", "{}");
  fs::resize_file(big, core::kMaxSmallFileBytes + 1);
  EXPECT_NE(scene_error_of([&] { read_recording_json(big); }).find("more than the limit of 1 MiB"),
            std::string::npos);
  fs::remove(big);
}

TEST(InputLimits, AByteOrderMarkBeforeTheHeaderIsDropped) {
  const fs::path f = scratch("bom.csv", "\xEF\xBB\xBFt_s,pot_V\n0,1.5\n0.005,1.6\n");
  const CsvColumns csv = read_csv(f, {{"t_s", ""}, {"pot_V", ""}});
  EXPECT_EQ(csv.header.front(), "t_s");
  EXPECT_EQ(csv.columns[1](1), 1.6);
  fs::remove(f);
}

TEST(InputLimits, ALongBadFieldIsEchoedCut) {
  const std::string field(10'000, 'x');
  const fs::path f = scratch("field.csv", "a\n" + field + "\n");
  const std::string msg = scene_error_of([&] { read_csv(f, {{"a", ""}}); });
  EXPECT_EQ(msg, f.string() + " line 2, column 'a': '" + std::string(core::kMaxEchoChars, 'x') +
                     "…' is not a finite number; repair or delete the line");
  fs::remove(f);
}

TEST(InputLimits, AHugeFrameNumberIsRefusedNotCast) {
  // 1e300 was cast to int (undefined behaviour) before it was compared.
  const fs::path f = scratch("frames.csv", "frame,t_s\n0,0\n1e300,0.033\n");
  EXPECT_EQ(scene_error_of([&] { read_frames_csv(f); }),
            f.string() + ":3: frame must be a whole number from 0 to 10^9");
  fs::remove(f);
}

}  // namespace
}  // namespace gyrorig::io
