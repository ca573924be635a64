// A sweep's files are the same bytes on another x86-64 CPU (docs/reliability.md, "Across
// machines"): the same binary under qemu-x86_64 -cpu Nehalem (no AVX, no FMA, another cache
// geometry) writes results.csv, summary.csv and cases.jsonl byte for byte as here. A sweep
// holds no truth trace, only the calibration's numbers and the as-built truth, which come
// through the ADC's rounding (the recording) or from the scene alone.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "gyrorig/io/sha256.hpp"
#include "sweep_fixtures.hpp"

namespace gyrorig {
namespace {

namespace fs = std::filesystem;

// Sensor-only: one physics run, 3 noise densities x 2 seeds, a 30 s swing.
const char* const kSensorSweep =
    "seeds: 2\n"
    "grid:\n"
    "  trial.max_duration_s: [30]\n"
    "  calibrate.bootstrap_replicates: [50]\n"
    "  sensors.board.gyro.axes.y.noise_density_dps_per_rtHz: [0.005, 0.02, 0.05]\n";

int sweep_into(const std::string& prefix, const std::string& file, const fs::path& out) {
  const std::string cmd = prefix + "'" + std::string(GYRORIG_BINARY) + "' sweep '" + file +
                          "' --no-figures --threads 2 --out '" + out.string() + "' >/dev/null 2>&1";
  return std::system(cmd.c_str());
}

TEST(SweepAcrossCpus, AnOlderCpuWritesTheSameFiles) {
  ASSERT_EQ(std::system("command -v qemu-x86_64 >/dev/null"), 0)
      << "qemu-x86_64 is missing: run scripts/setup.sh (Debian's qemu-user)";
  const testing::TempDir dir("sweep_cpus");
  const std::string file = testing::write_sweep(dir, kSensorSweep);
  const fs::path here = dir.path() / "here", older = dir.path() / "older";
  ASSERT_EQ(sweep_into("", file, here), 0);
  ASSERT_EQ(sweep_into("qemu-x86_64 -cpu Nehalem ", file, older), 0);
  for (const char* f : {"results.csv", "summary.csv", "cases.jsonl", "manifest.json"}) {
    ASSERT_TRUE(fs::exists(older / f)) << f;
    EXPECT_EQ(io::sha256_file(here / f), io::sha256_file(older / f)) << f;
  }
}

}  // namespace
}  // namespace gyrorig
