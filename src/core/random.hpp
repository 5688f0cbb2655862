// A small deterministic random source. We do not use <random>'s distributions:
// their output differs between standard libraries, and a seed must give the
// same idle motion everywhere.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace facsrig::core {

// xoshiro256** seeded through splitmix64 (Blackman & Vigna).
class Random {
 public:
  explicit Random(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& s : state_) {
      seed += 0x9e3779b97f4a7c15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      s = z ^ (z >> 31);
    }
    spare_ = false;
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(state_[1] * 5, 7) * 9;
    const std::uint64_t t = state_[1] << 17;
    state_[2] ^= state_[0];
    state_[3] ^= state_[1];
    state_[1] ^= state_[2];
    state_[0] ^= state_[3];
    state_[2] ^= t;
    state_[3] = rotl(state_[3], 45);
    return result;
  }

  // Uniform in [0, 1).
  double uniform() { return double(next() >> 11) * 0x1.0p-53; }

  bool chance(double p) { return uniform() < p; }

  // Normal(mean, sd) by the Box-Muller transform.
  double normal(double mean, double sd) {
    if (spare_) {
      spare_ = false;
      return mean + sd * spareValue_;
    }
    double u1 = 0.0;
    do u1 = uniform(); while (u1 <= 0.0);
    const double u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    const double a = 2.0 * std::numbers::pi * u2;
    spareValue_ = r * std::sin(a);
    spare_ = true;
    return mean + sd * r * std::cos(a);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t state_[4]{};
  bool spare_ = false;
  double spareValue_ = 0.0;
};

}  // namespace facsrig::core
