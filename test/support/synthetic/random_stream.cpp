// Copyright (c) 2026 The prominent authors. SPDX-License-Identifier: GPL-3.0-or-later
// Platform-independent random numbers from the raw output of std::mt19937_64.

#include "synthetic/synthetic_relief.h"

#include <cmath>

namespace prominent::synthetic {

namespace {
// 2^-53: the spacing of the doubles in [0.5, 1), so that (raw >> 11) * 2^-53 is exact and lies in [0, 1).
constexpr double inverse_two_to_53 = 1.0 / 9007199254740992.0;
}  // namespace

double Random_stream::uniform() {
  return static_cast<double>(engine_() >> 11) * inverse_two_to_53;
}

double Random_stream::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia's polar method: needs only sqrt (correctly rounded by IEEE 754) and one log per pair.
  double x = 0.0, y = 0.0, s = 0.0;
  do {
    x = 2.0 * uniform() - 1.0;
    y = 2.0 * uniform() - 1.0;
    s = x * x + y * y;
  } while (s >= 1.0 || s == 0.0);
  const double factor = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = y * factor;
  has_spare_ = true;
  return x * factor;
}

std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t stream) {
  // SplitMix64 (Steele, Lea, Flood 2014) of the seed offset by the stream index.
  std::uint64_t z = seed + (stream + 1) * 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

}  // namespace prominent::synthetic
