// recording.csv through the CSV reader (io/csv.hpp), asking for the columns calibrate asks
// for in a simulated trial: the time, the potentiometer and the two gyro axes.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.hpp"
#include "gyrorig/io/csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gyrorig;
  const auto file = fuzz::write_input("recording.csv", fuzz::as_text(data, size));
  return fuzz::run_one([&] {
    io::read_csv(file, {{"t_s", "time"},
                        {"pot_V", "pot"},
                        {"idg300_gyro_x_V", "gyro x"},
                        {"idg300_gyro_y_V", "gyro y"}});
  });
}
