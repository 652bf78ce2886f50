// cstate/kernel/number.hpp — exact numbers.
//
// Rational is GMP's mpq_class (always canonical: gcd 1, positive denominator), Integer is
// mpz_class. Every decision in cstate is the sign of an expression over these.
#pragma once

#include <gmpxx.h>

#include <cstddef>
#include <string>
#include <string_view>

namespace cstate {

using Integer = mpz_class;
using Rational = mpq_class;

/// The largest number of decimal digits in one digit string of a number (the digits of an
/// integer, of a numerator or a denominator, or of a decimal's mantissa, both sides of the
/// point together). 10,000 digits is ~33,000 bits: far beyond any coordinate a model needs,
/// and a file pays for each digit with a character, so memory stays proportional to it.
inline constexpr std::size_t max_number_digits = 10000;
/// The largest magnitude of a decimal exponent: "1e1000" and "1e-1000" are accepted,
/// "1e1001" is not. Doubles span 1e-324 .. 1e308, so every double written in decimal fits;
/// the limit keeps a 7-character token from becoming a number of millions of bits
/// (1e1000 is ~3,300 bits, 415 bytes).
inline constexpr long max_decimal_exponent = 1000;

/// Reads a number exactly. Accepted forms (optional leading sign):
///   integer "42", fraction "p/q" (q != 0), finite decimal "0.1", "-1.25e-3", ".5", "3.".
/// A decimal is read as the exact rational it denotes: "0.1" is 1/10, not the double.
/// Limits: at most max_number_digits digits in each digit string, an exponent of at most
/// max_decimal_exponent in magnitude (written with at most 6 digits after the sign).
/// Throws Input_error naming the token (at most ~60 characters of it, see excerpt() in
/// error.hpp) for anything else (empty, "nan", "inf", "1/0", "0x10", "1..2", trailing
/// garbage) or past the limits ("... has 12000 digits (at most 10000 are accepted)",
/// "... has the exponent 999999 (its magnitude may be at most 1000)").
Rational parse_rational(std::string_view token);

/// true iff parse_rational(token) would succeed; never throws.
bool is_rational_token(std::string_view token) noexcept;

/// "p/q", or "p" when q == 1. This is the form every exact number takes in cstate output.
std::string to_string(const Rational& r);

/// A double that is a nearest-ish approximation of r; for display and proposals only,
/// never for decisions.
double to_double(const Rational& r);

/// Number of bits of numerator plus denominator (for measuring bit growth).
std::size_t bit_size(const Rational& r);

}  // namespace cstate
