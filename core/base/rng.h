#pragma once
// Seeded, splittable random number generator used everywhere randomness is needed.

#include <array>
#include <cmath>
#include <cstdint>

namespace dojo::core {

/// Deterministic pseudo-random generator (xoshiro256**), seeded by SplitMix64; its whole state is four
/// 64-bit words so checkpoints can store and restore it exactly.
class Rng {
 public:
  /// The full generator state, as stored in checkpoints (including a pending spare normal sample).
  struct State {
    std::array<std::uint64_t, 4> words{};
    double spareNormal = 0.0;
    bool hasSpareNormal = false;
  };

  /// Creates a generator from a 64-bit seed; equal seeds give equal streams on every platform.
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  /// Restarts the stream from a seed.
  void reseed(std::uint64_t seed) {
    std::uint64_t x = seed;
    for (auto& word : m_state) word = splitMix64(x);
    m_hasSpareNormal = false;
  }

  /// Next raw 64-bit value.
  std::uint64_t next() {
    const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
    const std::uint64_t t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotl(m_state[3], 45);
    return result;
  }

  /// Uniform double in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform double in [low, high).
  double uniform(double low, double high) { return low + (high - low) * uniform(); }

  /// Uniform integer in [0, n); n must be positive. Uses rejection so there is no modulo bias.
  std::uint64_t integer(std::uint64_t n) {
    const std::uint64_t limit = UINT64_MAX - UINT64_MAX % n;
    std::uint64_t value = next();
    while (value >= limit) value = next();
    return value % n;
  }

  /// Standard normal sample by the Marsaglia polar method (pairs are generated, one kept spare).
  double normal() {
    if (m_hasSpareNormal) {
      m_hasSpareNormal = false;
      return m_spareNormal;
    }
    double u, v, s;
    do {
      u = uniform(-1.0, 1.0);
      v = uniform(-1.0, 1.0);
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    m_spareNormal = v * factor;
    m_hasSpareNormal = true;
    return u * factor;
  }

  /// Normal sample with the given mean and standard deviation.
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

  /// A new independent generator derived from this one (advances this stream by one value).
  Rng split() { return Rng(next() ^ 0x9E3779B97F4A7C15ull); }

  /// The complete state; restoring it continues the stream exactly.
  State state() const { return {m_state, m_spareNormal, m_hasSpareNormal}; }

  /// Restores a state previously returned by state().
  void setState(const State& state) {
    m_state = state.words;
    m_spareNormal = state.spareNormal;
    m_hasSpareNormal = state.hasSpareNormal;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitMix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  std::array<std::uint64_t, 4> m_state{};
  double m_spareNormal = 0.0;
  bool m_hasSpareNormal = false;
};

}  // namespace dojo::core
