#pragma once
// An exact, order-free sum of doubles: every double is an integer multiple of 2^-1074, so the
// sum is kept as one fixed-point integer in 32-bit chunks (each in an int64, with room for the
// carries of 512 additions; Neal, "Fast exact summation using small and large
// superaccumulators", 2015). Adding is exact, so any order and any grouping of the terms (threads,
// MPI ranks) gives the same bits: a sum over the cells of a distributed grid is the one-rank sum.
// The value is the exact sum rounded once to a double.
#include <array>
#include <bit>
#include <cstdint>
#include <string>

namespace uwb::checkpoint {
class Writer;
class Reader;
}  // namespace uwb::checkpoint

namespace uwb {

class ExactSum {
 public:
  static constexpr int kChunks = 67;  // 2^-1074 .. 2^1070 and the carries above

  void add(double x) {  // inline: it is the inner loop of the pressure solve's inner products
    const std::uint64_t bits = std::bit_cast<std::uint64_t>(x);
    std::uint64_t exp = (bits >> 52) & 0x7FF, mant = bits & ((std::uint64_t(1) << 52) - 1);
    if (exp == 0 || exp == 0x7FF) [[unlikely]] {
      if (exp == 0x7FF) return add_special(bits, mant);
      if (mant == 0) return;
      exp = 1;  // subnormal: the same scale as the smallest normal
    } else {
      mant |= std::uint64_t(1) << 52;
    }
    // x = mant 2^(exp - 1075) = mant 2^p units of 2^-1074: chunk c holds bits 32c .. 32c + 31.
    // The low 32 bits of mant 2^s go to chunk c, the rest (< 2^53) to chunk c + 1.
    const unsigned p = unsigned(exp - 1), c = p >> 5, s = p & 31;
    const std::int64_t low = std::int64_t((mant << s) & 0xFFFFFFFFu),
                       high = std::int64_t(mant >> (32 - s));
    const std::int64_t neg = -std::int64_t(bits >> 63);  // 0 or -1: (v ^ neg) - neg is -v
    chunk_[c] += (low ^ neg) - neg;
    chunk_[c + 1] += (high ^ neg) - neg;
    if (++adds_ == kAddsBeforeCarry) [[unlikely]]
      normalise();
  }
  void add(const ExactSum& o);
  ExactSum& operator+=(double x) { return add(x), *this; }
  /// The exact sum rounded to a double (NaN if a NaN or both infinities were added).
  double value() const;

  /// Chunks in [0, 2^32) but the top one (its sign the sum's): as MPI sums them, chunk by chunk.
  void normalise();
  std::array<std::int64_t, kChunks>& chunks() { return chunk_; }
  const std::array<std::int64_t, kChunks>& chunks() const { return chunk_; }
  /// Non-finite terms seen: bit 0 NaN, bit 1 +inf, bit 2 -inf (an MPI bitwise or).
  std::int64_t& special() { return special_; }

  /// In a checkpoint: the chunks themselves, so that a resumed sum goes on bit for bit.
  void save(checkpoint::Writer& w, const std::string& name) const;
  void load(const checkpoint::Reader& r, const std::string& name);

 private:
  std::array<std::int64_t, kChunks> chunk_{};
  std::int64_t special_ = 0;
  std::int64_t adds_ = 0;                                // since the last normalise
  static constexpr std::int64_t kAddsBeforeCarry = 512;  // each adds < 2^53 to a chunk
  void add_special(std::uint64_t bits, std::uint64_t mant);
};

}  // namespace uwb
