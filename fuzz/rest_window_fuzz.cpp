// A `--rest START:END` option (io/mapping_file.hpp: parse_time_window), one per input line.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/io/mapping_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  for (const std::string_view line : fuzz::lines_of(fuzz::as_text(data, size))) {
    fuzz::run_one([&] { io::parse_time_window(std::string(line)); });
  }
  return 0;
}
