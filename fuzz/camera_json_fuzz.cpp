// camera.json (io/camera_files.hpp): the pinhole camera, swing plane and markers.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/io/camera_files.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  const auto file = fuzz::write_input("camera.json", fuzz::as_text(data, size));
  return fuzz::run_one([&] { io::read_camera_json(file); });
}
