#pragma once
// Sobol's low-discrepancy sequence in up to 32 dimensions, with the direction numbers of Joe
// and Kuo (new-joe-kuo-6.21201, "Constructing Sobol sequences with better two-dimensional
// projections", SIAM J. Sci. Comput. 30, 2008), Gray-code order, 32-bit. Point 0 is the
// origin; samplers skip it (an inverse CDF maps 0 to the distribution's end).
#include <cstdint>
#include <vector>

namespace gyrorig::sweep {

class SobolSequence {
 public:
  static constexpr int kMaxDimensions = 32;
  // Throws std::invalid_argument for dimensions outside 1 ... kMaxDimensions.
  explicit SobolSequence(int dimensions);

  int dimensions() const { return dims_; }
  // The next point in [0, 1)^d (the first call gives point 0, the origin).
  const std::vector<double>& next();

 private:
  int dims_;
  std::uint64_t index_ = 0;
  std::vector<std::uint32_t> x_;          // the current point's integers
  std::vector<std::uint32_t> direction_;  // dims x 32 direction numbers v_j * 2^32
  std::vector<double> point_;
};

}  // namespace gyrorig::sweep
