#include "gyrorig/sweep/sobol_sequence.hpp"

#include <stdexcept>
#include <string>

namespace gyrorig::sweep {

namespace {

// new-joe-kuo-6.21201, dimensions 2 ... 32: degree s, coefficients a, initial m_1 ... m_s.
struct JoeKuo {
  int s;
  std::uint32_t a;
  std::uint32_t m[7];
};

constexpr JoeKuo kJoeKuo[] = {
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
    {5, 11, {1, 1, 5, 1, 1}},
    {5, 13, {1, 1, 1, 3, 11}},
    {5, 14, {1, 3, 5, 5, 31}},
    {6, 1, {1, 3, 3, 9, 7, 49}},
    {6, 13, {1, 1, 1, 15, 21, 21}},
    {6, 16, {1, 3, 1, 13, 27, 49}},
    {6, 19, {1, 1, 1, 15, 7, 5}},
    {6, 22, {1, 3, 1, 15, 13, 25}},
    {6, 25, {1, 1, 5, 5, 19, 61}},
    {7, 1, {1, 3, 7, 11, 23, 15, 103}},
    {7, 4, {1, 3, 7, 13, 13, 15, 69}},
    {7, 7, {1, 1, 3, 13, 7, 35, 63}},
    {7, 8, {1, 3, 5, 9, 1, 25, 53}},
    {7, 14, {1, 3, 1, 13, 9, 35, 107}},
    {7, 19, {1, 3, 1, 5, 27, 61, 31}},
    {7, 21, {1, 1, 5, 11, 19, 41, 61}},
    {7, 28, {1, 3, 5, 3, 3, 13, 69}},
    {7, 31, {1, 1, 7, 13, 1, 19, 1}},
    {7, 32, {1, 3, 7, 5, 13, 19, 59}},
    {7, 37, {1, 1, 3, 9, 25, 29, 41}},
    {7, 41, {1, 3, 5, 13, 23, 1, 55}},
    {7, 42, {1, 3, 7, 3, 13, 59, 17}},
};
static_assert(sizeof kJoeKuo / sizeof kJoeKuo[0] == SobolSequence::kMaxDimensions - 1);

constexpr int kBits = 32;

// Direction numbers V_1 ... V_32 (left-aligned in 32 bits) of one dimension.
void directions(int dim, std::uint32_t* v) {
  if (dim == 0) {  // van der Corput
    for (int i = 0; i < kBits; ++i) v[i] = std::uint32_t{1} << (kBits - 1 - i);
    return;
  }
  const JoeKuo& p = kJoeKuo[dim - 1];
  for (int i = 0; i < p.s; ++i) v[i] = p.m[i] << (kBits - 1 - i);
  for (int i = p.s; i < kBits; ++i) {
    v[i] = v[i - p.s] ^ (v[i - p.s] >> p.s);
    for (int k = 1; k < p.s; ++k) {
      if ((p.a >> (p.s - 1 - k)) & 1u) v[i] ^= v[i - k];
    }
  }
}

}  // namespace

SobolSequence::SobolSequence(int dimensions) : dims_(dimensions) {
  if (dimensions < 1 || dimensions > kMaxDimensions) {
    throw std::invalid_argument("SobolSequence: " + std::to_string(dimensions) +
                                " dimensions (1 to " + std::to_string(kMaxDimensions) + ")");
  }
  const auto d = static_cast<std::size_t>(dims_);
  x_.assign(d, 0);
  point_.assign(d, 0.0);
  direction_.assign(d * kBits, 0);
  for (int j = 0; j < dims_; ++j) directions(j, &direction_[static_cast<std::size_t>(j) * kBits]);
}

const std::vector<double>& SobolSequence::next() {
  if (index_ > 0) {
    // Gray code: point n differs from point n - 1 by the direction of n - 1's lowest zero bit.
    int c = 0;
    for (std::uint64_t n = index_ - 1; n & 1u; n >>= 1) ++c;
    if (c >= kBits) throw std::out_of_range("SobolSequence: more than 2^32 points");
    for (std::size_t j = 0; j < x_.size(); ++j) x_[j] ^= direction_[j * kBits + c];
  }
  for (std::size_t j = 0; j < x_.size(); ++j) point_[j] = static_cast<double>(x_[j]) * 0x1p-32;
  ++index_;
  return point_;
}

}  // namespace gyrorig::sweep
