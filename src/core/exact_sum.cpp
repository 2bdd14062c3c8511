#include "uwblast/core/exact_sum.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/error.hpp"

namespace uwb {

void ExactSum::add_special(std::uint64_t bits, std::uint64_t mant) {
  special_ |= mant != 0 ? 1 : (bits >> 63) ? 4 : 2;
}

void ExactSum::add(const ExactSum& o) {
  ExactSum b = o;
  normalise(), b.normalise();
  for (int c = 0; c < kChunks; ++c) chunk_[c] += b.chunk_[c];
  special_ |= o.special_;
  adds_ = 2;
}

void ExactSum::normalise() {
  for (int c = 0; c + 1 < kChunks; ++c) {
    const std::int64_t carry = chunk_[c] >> 32;  // floor: the chunk keeps [0, 2^32)
    chunk_[c] -= carry * (std::int64_t(1) << 32);
    chunk_[c + 1] += carry;
  }
  adds_ = 0;
}

void ExactSum::save(checkpoint::Writer& w, const std::string& name) const {
  ExactSum n = *this;
  n.normalise();
  std::vector<std::int64_t> v(n.chunk_.begin(), n.chunk_.end());
  v.push_back(special_);
  w.put(name, v);
}

void ExactSum::load(const checkpoint::Reader& r, const std::string& name) {
  std::vector<std::int64_t> v;
  r.get(name, v);
  if (v.size() != kChunks + 1)
    throw Error("checkpoint: '" + name + "' is not an exact sum (" + std::to_string(v.size()) +
                " entries, expected " + std::to_string(kChunks + 1) + ")");
  std::copy(v.begin(), v.begin() + kChunks, chunk_.begin());
  special_ = v.back();
  adds_ = 0;
}

double ExactSum::value() const {
  if (special_ & 1 || (special_ & 6) == 6) return std::numeric_limits<double>::quiet_NaN();
  if (special_ & 2) return std::numeric_limits<double>::infinity();
  if (special_ & 4) return -std::numeric_limits<double>::infinity();
  ExactSum n = *this;
  n.normalise();
  // Normalised, the top chunk carries the sign; a negative sum is rounded as its magnitude, so
  // that no two large chunks cancel in floating point.
  const bool negative = n.chunk_[kChunks - 1] < 0;
  if (negative) {
    for (auto& c : n.chunk_) c = -c;
    n.normalise();
  }
  // From the top down: the first chunks give the value, the rest round it (the same chunks give
  // the same bits).
  double v = 0;
  for (int c = kChunks - 1; c >= 0; --c)
    if (n.chunk_[c] != 0) v += std::ldexp(double(n.chunk_[c]), 32 * c - 1074);
  return negative ? -v : v;
}

}  // namespace uwb
