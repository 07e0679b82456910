#pragma once
// An exact sum of doubles (a long fixed-point accumulator, after Kulisch): every finite double is
// an integer multiple of 2^-1074, so the sum is held as that integer in 32-bit digits (kept in
// 64-bit words, so carries wait). Adding is exact and the order of the additions does not matter,
// so a total over particles spread in any way over threads or processes has the same bits: the
// digits of several accumulators are summed as integers (Reduction::sum) and rounded once.
// Used for the time series' sums (energies, momentum, mean damage, plate force and power).
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace sim {

class ExactSum {
 public:
  static constexpr int kDigits = 68;  ///< 32-bit digits from 2^-1074 past 2^1024 (2176 bits)
  using Digits = std::array<std::int64_t, kDigits>;

  void add(double x) {
    if (x == 0) return;
    if (!std::isfinite(x)) {
      special_ += x;  // inf, -inf or NaN: the sum is that (inf + -inf = NaN)
      return;
    }
    std::uint64_t bits;
    std::memcpy(&bits, &x, sizeof bits);
    const int biased = static_cast<int>((bits >> 52) & 0x7ff);
    std::uint64_t mantissa = bits & ((std::uint64_t{1} << 52) - 1);
    if (biased) mantissa |= std::uint64_t{1} << 52;  // normal: the hidden bit
    // x = +-mantissa * 2^(position - 1074), position = max(biased, 1) - 1
    const int position = (biased ? biased : 1) - 1;
    const int digit = position / 32, shift = position % 32;
    const unsigned __int128 wide = static_cast<unsigned __int128>(mantissa) << shift;  // < 2^85
    const std::int64_t sign = bits >> 63 ? -1 : 1;
    digits_[digit] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(wide) & 0xffffffffu);
    digits_[digit + 1] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(wide >> 32) & 0xffffffffu);
    digits_[digit + 2] += sign * static_cast<std::int64_t>(static_cast<std::uint64_t>(wide >> 64));
    // Each word takes up to 2^31 additions of a digit before it could overflow: carry before then.
    if (++pending_ == (std::int64_t{1} << 30)) normalize();
  }
  ExactSum& operator+=(const ExactSum& o) {
    normalize();
    ExactSum b = o;
    b.normalize();
    for (int k = 0; k < kDigits; ++k) digits_[k] += b.digits_[k];
    special_ += b.special_;
    normalize();
    return *this;
  }

  /// The sum, rounded to a double (a function of the exact sum alone, so the same bits for any
  /// order of the additions).
  double value() const {
    if (special_ != 0 || std::isnan(special_)) return special_;
    ExactSum n = *this;
    n.normalize();
    // Two's complement digits: the top word's sign is the sum's.
    const bool negative = n.digits_[kDigits - 1] < 0;
    if (negative) n.negate();
    int top = kDigits - 1;
    while (top >= 0 && n.digits_[top] == 0) --top;
    if (top < 0) return 0.0;
    // The top three digits hold at least 65 significant bits; below them only a sticky bit matters
    // for rounding, and its effect is below the double's last place here (truncation at 2^-11 ulp).
    double v = 0;
    for (int k = std::max(0, top - 2); k <= top; ++k)
      v += std::ldexp(static_cast<double>(n.digits_[k]), 32 * k - 1074);
    return negative ? -v : v;
  }

  /// The digits (carried: each in [0, 2^32) but the top, which is signed), for a reduction.
  Digits digits() const {
    ExactSum n = *this;
    n.normalize();
    return n.digits_;
  }
  static ExactSum from(const Digits& d, double special = 0) {
    ExactSum s;
    s.digits_ = d;
    s.special_ = special;
    s.normalize();
    return s;
  }
  double special() const { return special_; }

 private:
  void normalize() {
    for (int k = 0; k + 1 < kDigits; ++k) {
      const std::int64_t carry = digits_[k] >> 32;  // floor division: the digit stays in [0, 2^32)
      digits_[k] -= carry * (std::int64_t{1} << 32);
      digits_[k + 1] += carry;
    }
    pending_ = 0;
  }
  void negate() {  // of normalized digits
    for (auto& d : digits_) d = -d;
    normalize();
  }

  Digits digits_{};
  double special_ = 0;
  std::int64_t pending_ = 0;
};

}  // namespace sim
