#pragma once
// Platform-independent seeded uniform numbers: std::mt19937 is fully specified by the standard,
// the std:: distributions are not, so trained models stay identical across standard libraries.

#include <cstdint>
#include <random>

namespace auvsim {

// Uniform in the open interval (0, 1).
inline double SeededUniform(std::mt19937* generator) {
  return (static_cast<double>((*generator)()) + 0.5) / 4294967296.0;
}

// Uniform integer in [0, count), count >= 1.
inline int SeededIndex(std::mt19937* generator, int count) {
  const int index = static_cast<int>(SeededUniform(generator) * count);
  return index < count ? index : count - 1;
}

}  // namespace auvsim
