// The mapping file for a real logger's files (io/mapping_file.hpp), then merged over an
// empty mapping as calibrate does with its options.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/io/mapping_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  const auto file = fuzz::write_input("mapping.json", fuzz::as_text(data, size));
  return fuzz::run_one([&] { io::merge_mappings(io::read_mapping_file(file), {}); });
}
