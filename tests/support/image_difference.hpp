#pragma once
// How far one rendered frame is from another, and the tolerance that says "the same frame"
// across llvmpipe builds and CPUs. The same Mesa build on the same kind of CPU draws the same
// bytes; llvmpipe compiles its shaders for the CPU it runs on (SSE4.2, AVX2, AVX-512 widths),
// and another width or LLVM version may round shading by a level or two and flip the
// coverage of a few edge samples. Measured: the paper run's 20 frames on a CPU without AVX
// (qemu-x86_64 -cpu Nehalem) against this machine's AVX-512 differ in 29 of 6 144 000 pixels,
// by up to 23 levels. So: the mean absolute difference at most 0.25 levels (a level on every
// pixel of the rig, which covers under a fifth of the frame), and at most 0.05 % of the
// pixels (150 of a 640 x 480 frame) off by more than 16 levels. The rig is thin in the frame,
// so a real geometric change moves few pixels: turning the pendulum by 0.3 deg (1.5 px at the
// bob) breaks the second bound (renders_gl_golden_frame_test.cpp checks that it does).
#include <algorithm>
#include <cstddef>
#include <cstdlib>

#include "gyrorig/renders/image.hpp"

namespace gyrorig::test {

struct ImageDifference {
  double mean_abs = 0.0;
  double fraction_far = 0.0;
};

inline ImageDifference image_difference(const renders::RgbImage& a, const renders::RgbImage& b) {
  ImageDifference d;
  std::size_t far = 0;
  double sum = 0.0;
  for (std::size_t i = 0; i + 2 < a.rgb.size() && i + 2 < b.rgb.size(); i += 3) {
    int worst = 0;
    for (std::size_t k = 0; k < 3; ++k) {
      const int e = std::abs(int(a.rgb[i + k]) - int(b.rgb[i + k]));
      sum += e;
      worst = std::max(worst, e);
    }
    far += worst > 16;
  }
  d.mean_abs = sum / static_cast<double>(std::max<std::size_t>(1, a.rgb.size()));
  d.fraction_far =
      static_cast<double>(far) / static_cast<double>(std::max<std::size_t>(1, a.rgb.size() / 3));
  return d;
}

inline bool same_frame(const ImageDifference& d) {
  return d.mean_abs <= 0.25 && d.fraction_far <= 0.0005;
}

}  // namespace gyrorig::test
