// cstate/kernel/internal/int128.hpp — checked 128-bit integers: a cheap exact stage between
// an interval filter and GMP (relation() in the kernel, detect() in contact/).
//
// Every operation is exact or throws CGAL::Uncertain_conversion_exception ("128-bit
// overflow"), the exception an uncertain interval sign throws, so a caller that falls back
// to mpz on an uncertain filter falls back on an overflow too. Internal (not installed API).
#pragma once

#include "cstate/kernel/number.hpp"

#include <CGAL/Uncertain.h>

#include <cstdint>
#include <optional>

namespace cstate::internal {

// The GCC/Clang extension type, named once here (so -Wpedantic says nothing elsewhere).
__extension__ using int128_t = __int128;
__extension__ using uint128_t = unsigned __int128;

/// Exact integers in 128 bits with checked +, −, ×.
struct Int128 {
  int128_t v = 0;
  Int128() = default;
  Int128(int x) : v(x) {}  // NOLINT: literals T(0), T(1), T(2) in generic code
  static Int128 raw(int128_t x) {
    Int128 r;
    r.v = x;
    return r;
  }
};
[[noreturn]] inline void int128_overflow() { throw CGAL::Uncertain_conversion_exception("128-bit overflow"); }
inline Int128 operator+(const Int128& a, const Int128& b) {
  int128_t r;
  if (__builtin_add_overflow(a.v, b.v, &r)) int128_overflow();
  return Int128::raw(r);
}
inline Int128 operator-(const Int128& a, const Int128& b) {
  int128_t r;
  if (__builtin_sub_overflow(a.v, b.v, &r)) int128_overflow();
  return Int128::raw(r);
}
inline Int128 operator-(const Int128& a) { return Int128(0) - a; }
inline Int128 operator*(const Int128& a, const Int128& b) {
  // Factors within 64 bits (the usual case) make one 64 × 64 → 128-bit multiply, which
  // cannot overflow; otherwise the checked 128-bit product.
  const auto a64 = static_cast<std::int64_t>(a.v), b64 = static_cast<std::int64_t>(b.v);
  if (a64 == a.v && b64 == b.v) return Int128::raw(static_cast<int128_t>(a64) * b64);
  int128_t r;
  if (__builtin_mul_overflow(a.v, b.v, &r)) int128_overflow();
  return Int128::raw(r);
}
inline bool operator<(const Int128& a, const Int128& b) { return a.v < b.v; }
inline bool operator==(const Int128& a, const Int128& b) { return a.v == b.v; }

/// z as an Int128 when it has at most `bits` bits (bits <= 126), nothing otherwise.
inline std::optional<Int128> to_int128(const Integer& z, std::size_t bits = 62) {
  if (bits > 126) bits = 126;
  if (mpz_sizeinbase(z.get_mpz_t(), 2) > bits) return std::nullopt;
  if (mpz_fits_slong_p(z.get_mpz_t())) return Int128::raw(static_cast<int128_t>(z.get_si()));
  // |z| < 2^126 but wider than a long: its two low 64-bit limbs (GMP stores |z| in limbs).
  static_assert(GMP_NUMB_BITS == 64, "64-bit GMP limbs expected");
  const uint128_t mag = (static_cast<uint128_t>(mpz_getlimbn(z.get_mpz_t(), 1)) << 64) |
                        static_cast<uint128_t>(mpz_getlimbn(z.get_mpz_t(), 0));
  const int128_t r = static_cast<int128_t>(mag);
  return Int128::raw(sgn(z) < 0 ? -r : r);
}

}  // namespace cstate::internal
