// Exact number parsing and printing. A decimal token denotes the rational it spells out.
#include "cstate/kernel/number.hpp"

#include "cstate/kernel/error.hpp"

#include <algorithm>
#include <cctype>
#include <string>

namespace cstate {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

Integer digits_to_integer(std::string_view s) {
  Integer z;
  z.set_str(std::string(s), 10);
  return z;
}

enum class Defect { none, not_a_number, too_many_digits, exponent_too_large };

struct Parsed {
  Rational value;
  Defect defect = Defect::none;
  std::size_t digits = 0;  // the longest digit string (too_many_digits)
  std::string exponent;    // the exponent as written (exponent_too_large)
};

Parsed good(Rational r) {
  Parsed p;
  p.value = std::move(r);
  return p;
}

Parsed bad(Defect d) {
  Parsed p;
  p.defect = d;
  return p;
}

// Parses [sign] digits [. digits] [e [sign] digits] or [sign] digits / digits, within the
// limits of number.hpp (checked before any big number is made).
Parsed try_parse(std::string_view t) {
  if (t.empty()) return bad(Defect::not_a_number);
  bool negative = false;
  std::string_view s = t;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (s.empty()) return bad(Defect::not_a_number);
  auto too_long = [](std::size_t n) {
    Parsed p = bad(Defect::too_many_digits);
    p.digits = n;
    return p;
  };
  if (auto slash = s.find('/'); slash != std::string_view::npos) {
    std::string_view num = s.substr(0, slash), den = s.substr(slash + 1);
    if (!all_digits(num) || !all_digits(den)) return bad(Defect::not_a_number);
    if (std::max(num.size(), den.size()) > max_number_digits) return too_long(std::max(num.size(), den.size()));
    Integer d = digits_to_integer(den);
    if (d == 0) return bad(Defect::not_a_number);
    Rational r(digits_to_integer(num), d);
    r.canonicalize();
    return good(negative ? Rational(-r) : r);
  }
  // Decimal with optional exponent.
  std::string_view mantissa = s, exponent;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    mantissa = s.substr(0, e);
    exponent = s.substr(e + 1);
    if (exponent.empty()) return bad(Defect::not_a_number);
  }
  std::string_view int_part = mantissa, frac_part;
  if (auto dot = mantissa.find('.'); dot != std::string_view::npos) {
    int_part = mantissa.substr(0, dot);
    frac_part = mantissa.substr(dot + 1);
    if (int_part.empty() && frac_part.empty()) return bad(Defect::not_a_number);
    if (!int_part.empty() && !all_digits(int_part)) return bad(Defect::not_a_number);
    if (!frac_part.empty() && !all_digits(frac_part)) return bad(Defect::not_a_number);
  } else if (!all_digits(int_part)) {
    return bad(Defect::not_a_number);
  }
  long exp10 = 0;
  if (!exponent.empty()) {
    bool eneg = false;
    std::string_view ed = exponent;
    if (ed[0] == '+' || ed[0] == '-') {
      eneg = ed[0] == '-';
      ed.remove_prefix(1);
    }
    if (!all_digits(ed)) return bad(Defect::not_a_number);
    // Leading zeros carry no value; compare the significant digits with the limit.
    std::string_view sig = ed.substr(std::min(ed.find_first_not_of('0'), ed.size()));
    if (sig.size() > 6 || std::stol(std::string(sig.empty() ? "0" : sig)) > max_decimal_exponent) {
      Parsed p = bad(Defect::exponent_too_large);
      p.exponent = std::string(exponent);
      return p;
    }
    exp10 = std::stol(std::string(sig.empty() ? "0" : sig));
    if (eneg) exp10 = -exp10;
  }
  if (int_part.size() + frac_part.size() > max_number_digits) return too_long(int_part.size() + frac_part.size());
  std::string digits;
  digits.reserve(int_part.size() + frac_part.size() + 1);
  digits.append(int_part.data(), int_part.size());
  digits.append(frac_part.data(), frac_part.size());
  if (digits.empty()) digits.push_back('0');
  exp10 -= static_cast<long>(frac_part.size());
  Integer n = digits_to_integer(digits);
  Integer p;
  mpz_ui_pow_ui(p.get_mpz_t(), 10, static_cast<unsigned long>(exp10 < 0 ? -exp10 : exp10));
  Rational r = exp10 < 0 ? Rational(n, p) : Rational(n * p);
  r.canonicalize();
  return good(negative ? Rational(-r) : r);
}

}  // namespace

Rational parse_rational(std::string_view token) {
  Parsed p = try_parse(token);
  // Built by appending: GCC 12 warns (-Wrestrict, a false positive) on "'" + std::string&&.
  std::string shown(1, '\'');
  shown += excerpt(token);
  shown += '\'';
  switch (p.defect) {
    case Defect::none: return p.value;
    case Defect::too_many_digits:
      throw Input_error(shown + " has " + std::to_string(p.digits) + " digits (at most " +
                        std::to_string(max_number_digits) + " are accepted)");
    case Defect::exponent_too_large:
      throw Input_error(shown + " has the exponent " + excerpt(p.exponent, 20) + " (its magnitude may be at most " +
                        std::to_string(max_decimal_exponent) + ")");
    case Defect::not_a_number: break;
  }
  if (token.empty()) throw Input_error("empty number");
  throw Input_error(shown + " is not an exact number (expected an integer, p/q or a finite decimal)");
}

bool is_rational_token(std::string_view token) noexcept {
  try {
    return try_parse(token).defect == Defect::none;
  } catch (...) {
    return false;
  }
}

std::string to_string(const Rational& r) {
  if (r.get_den() == 1) return r.get_num().get_str();
  return r.get_num().get_str() + "/" + r.get_den().get_str();
}

double to_double(const Rational& r) { return r.get_d(); }

std::size_t bit_size(const Rational& r) {
  return mpz_sizeinbase(r.get_num_mpz_t(), 2) + mpz_sizeinbase(r.get_den_mpz_t(), 2);
}

}  // namespace cstate
