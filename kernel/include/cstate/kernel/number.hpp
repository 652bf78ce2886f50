// cstate/kernel/number.hpp — exact numbers.
//
// Rational is GMP's mpq_class (always canonical: gcd 1, positive denominator), Integer is
// mpz_class. Every decision in cstate is the sign of an expression over these.
#pragma once

#include <gmpxx.h>

#include <string>
#include <string_view>

namespace cstate {

using Integer = mpz_class;
using Rational = mpq_class;

/// Reads a number exactly. Accepted forms (optional leading sign):
///   integer "42", fraction "p/q" (q != 0), finite decimal "0.1", "-1.25e-3", ".5", "3.".
/// A decimal is read as the exact rational it denotes: "0.1" is 1/10, not the double.
/// Throws Input_error naming the token for anything else (empty, "nan", "inf", "1/0",
/// "0x10", "1..2", trailing garbage).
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
