// recording.json (io/recording_files.hpp): the logger, the channels and their datasheets.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/io/recording_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  const auto file = fuzz::write_input("recording.json", fuzz::as_text(data, size));
  return fuzz::run_one([&] { io::read_recording_json(file); });
}
