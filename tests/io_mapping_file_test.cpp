// The mapping file (io/src/mapping_file.cpp) on inputs the fuzzers of fuzz/ turned up: each is
// refused with core::InputError naming the file and key, never undefined behaviour.
#include "gyrorig/io/mapping_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "gyrorig/core/error.hpp"
#include "support/run_gyrorig.hpp"

namespace gyrorig::io {
namespace {

// adc.bits of 1e300: its cast to int was undefined behaviour (UBSan in fuzz_mapping_file).
TEST(MappingFile, AdcBitsThatAreNoIntAreRefused) {
  const testing::TempDir dir("io_mapping_file");
  const auto f = dir.path() / "mapping.json";
  std::ofstream(f) << R"({"adc": {"bits": 1e300, "vref_V": 3.3}})";
  try {
    read_mapping_file(f);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              f.string() +
                  ".adc.bits: value 1e+300 is out of range: must be between 1 and 32 "
                  "(an ADC has 1 to 32 bits)");
  }
  std::ofstream(f) << R"({"adc": {"bits": 10, "vref_V": 3.3}})";
  EXPECT_EQ(read_mapping_file(f).adc_bits, 10);
}

// A number past double (1e400): out_of_range from the parser, now "not valid JSON" (the
// class fuzz_camera_json found in every JSON reader).
TEST(MappingFile, ANumberPastDoubleIsInvalidJson) {
  const testing::TempDir dir("io_mapping_file");
  const auto f = dir.path() / "mapping.json";
  std::ofstream(f) << R"({"release_t_s": -1e400})";
  EXPECT_THROW(read_mapping_file(f), core::InputError);
}

// A digital gyro's pot units and output step (issue 21, item 6): read, in their domain, and
// merged like every other key.
TEST(MappingFile, APotsUnitsAndADigitalGyrosStepAreReadAndChecked) {
  const testing::TempDir dir("io_mapping_file");
  const auto f = dir.path() / "mapping.json";
  std::ofstream(f) << R"({"units": "dps", "pot": {"units": "counts"},
                          "datasheet": {"lsb_dps": 0.00875}})";
  const InputMapping m = read_mapping_file(f);
  EXPECT_EQ(m.pot_units, "counts");
  EXPECT_EQ(m.gyro_lsb_dps, 0.00875);
  InputMapping over;
  over.pot_units = "V";
  EXPECT_EQ(merge_mappings(m, over).pot_units, "V");
  EXPECT_EQ(merge_mappings(m, over).gyro_lsb_dps, 0.00875);
  std::ofstream(f) << R"({"pot": {"units": "dps"}})";
  EXPECT_THROW(read_mapping_file(f), core::InputError);
  std::ofstream(f) << R"({"datasheet": {"lsb_dps": 0}})";
  try {
    read_mapping_file(f);
    FAIL() << "no error";
  } catch (const core::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(".datasheet.lsb_dps"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gyrorig::io
