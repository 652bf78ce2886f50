// Exact number parsing and printing. A decimal token denotes the rational it spells out.
#include "cstate/kernel/number.hpp"

#include "cstate/kernel/error.hpp"

#include <cctype>
#include <optional>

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

// Parses [sign] digits [. digits] [e [sign] digits] or [sign] digits / digits.
std::optional<Rational> try_parse(std::string_view t) {
  if (t.empty()) return std::nullopt;
  bool negative = false;
  std::string_view s = t;
  if (s[0] == '+' || s[0] == '-') {
    negative = s[0] == '-';
    s.remove_prefix(1);
  }
  if (s.empty()) return std::nullopt;
  if (auto slash = s.find('/'); slash != std::string_view::npos) {
    std::string_view num = s.substr(0, slash), den = s.substr(slash + 1);
    if (!all_digits(num) || !all_digits(den)) return std::nullopt;
    Integer d = digits_to_integer(den);
    if (d == 0) return std::nullopt;
    Rational r(digits_to_integer(num), d);
    r.canonicalize();
    return negative ? Rational(-r) : r;
  }
  // Decimal with optional exponent.
  std::string_view mantissa = s, exponent;
  if (auto e = s.find_first_of("eE"); e != std::string_view::npos) {
    mantissa = s.substr(0, e);
    exponent = s.substr(e + 1);
    if (exponent.empty()) return std::nullopt;
  }
  std::string_view int_part = mantissa, frac_part;
  if (auto dot = mantissa.find('.'); dot != std::string_view::npos) {
    int_part = mantissa.substr(0, dot);
    frac_part = mantissa.substr(dot + 1);
    if (int_part.empty() && frac_part.empty()) return std::nullopt;
    if (!int_part.empty() && !all_digits(int_part)) return std::nullopt;
    if (!frac_part.empty() && !all_digits(frac_part)) return std::nullopt;
  } else if (!all_digits(int_part)) {
    return std::nullopt;
  }
  long exp10 = 0;
  if (!exponent.empty()) {
    bool eneg = false;
    std::string_view ed = exponent;
    if (ed[0] == '+' || ed[0] == '-') {
      eneg = ed[0] == '-';
      ed.remove_prefix(1);
    }
    if (!all_digits(ed) || ed.size() > 6) return std::nullopt;  // |exponent| < 10^6
    exp10 = std::stol(std::string(ed));
    if (eneg) exp10 = -exp10;
  }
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
  return negative ? Rational(-r) : r;
}

}  // namespace

Rational parse_rational(std::string_view token) {
  if (auto r = try_parse(token)) return *r;
  std::string shown(token.substr(0, 40));
  if (token.size() > 40) shown += "...";
  if (token.empty()) throw Input_error("empty number");
  throw Input_error("'" + shown + "' is not an exact number (expected an integer, p/q or a finite decimal)");
}

bool is_rational_token(std::string_view token) noexcept {
  try {
    return try_parse(token).has_value();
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
