// pot_static.csv (io/recording_files.hpp), in volts or in counts: the first input byte picks
// the reader's ADC setting (recording in counts or not, a positive count size or none).
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/io/recording_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  if (size == 0) return 0;
  const bool counts = (data[0] & 1) != 0;
  const double volts_per_count = (data[0] & 2) != 0 ? 3.3 / 1024.0 : 0.0;
  const auto file = fuzz::write_input("pot_static.csv", fuzz::as_text(data + 1, size - 1));
  return fuzz::run_one([&] { io::read_pot_static_csv(file, counts, volts_per_count); });
}
