#include "core/reading.h"

#include <algorithm>
#include <climits>

namespace dob {
namespace {

// Exact text of a rational: a finite decimal when the denominator is 2^a·5^b, else "p/q". Small
// numbers (the usual coefficients) take a machine-integer path: an echo runs on every request.
std::string NumberText(const Rational& q) {
  const mpz_srcptr num = q.get_num_mpz_t(), den = q.get_den_mpz_t();
  if (mpz_fits_slong_p(num) != 0 && mpz_fits_slong_p(den) != 0) {
    long n = mpz_get_si(num), d = mpz_get_si(den);
    if (d == 1) return std::to_string(n);
    int twos = 0, fives = 0;
    long rest = d;
    while (rest % 2 == 0) rest /= 2, ++twos;
    while (rest % 5 == 0) rest /= 5, ++fives;
    const int digits = std::max(twos, fives);
    if (rest == 1 && digits <= 18) {
      // q = n/d = N/10^digits with N = n·(10^digits/d), exactly (10^18 fits a long long).
      long long scale = 1;
      for (int i = 0; i < digits; ++i) scale *= 10;
      long long whole = 0;
      if (!__builtin_mul_overflow(static_cast<long long>(n), scale / d, &whole) && whole != LLONG_MIN) {
        std::string text = std::to_string(whole < 0 ? -whole : whole);
        if (static_cast<int>(text.size()) <= digits) text.insert(0, static_cast<std::size_t>(digits) + 1 - text.size(), '0');
        text.insert(text.size() - static_cast<std::size_t>(digits), 1, '.');
        return whole < 0 ? "-" + text : text;
      }
    }
    if (rest != 1) return std::to_string(n) + "/" + std::to_string(d);
  }
  Integer d = q.get_den();
  int twos = 0, fives = 0;
  while (mpz_divisible_ui_p(d.get_mpz_t(), 2) != 0) d /= 2, ++twos;
  while (mpz_divisible_ui_p(d.get_mpz_t(), 5) != 0) d /= 5, ++fives;
  if (d != 1) return ToString(q);
  const int digits = std::max(twos, fives);
  return digits == 0 ? ToString(q) : ToDecimal(q, digits);
}

// |q| as text (NumberText of its absolute value), without copying q.
std::string MagnitudeText(const Rational& q) {
  if (sgn(q) >= 0) return NumberText(q);
  std::string text = NumberText(q);
  return text.substr(1);
}

std::string PowerText(int k, const std::string& variable) {
  return k == 0 ? "" : k == 1 ? variable : variable + "^" + std::to_string(k);
}

// Σ terms in descending powers of s, zero coefficients left out; `lo(k)` and `hi(k)` are the
// bounds of the coefficient of s^k (the same for an exact one), n the degree.
template <class Lo, class Hi>
std::string PolynomialText(int n, const Lo& lo, const Hi& hi) {
  std::string out;
  out.reserve(static_cast<std::size_t>(16 * (n + 1)));
  for (int k = n; k >= 0; --k) {
    const Rational& a = lo(k);
    const Rational& b = hi(k);
    const bool exact = a == b;
    if (exact && sgn(a) == 0) continue;
    const bool negative = exact && sgn(a) < 0;
    out += out.empty() ? (negative ? "-" : "") : (negative ? " - " : " + ");
    if (!exact) {
      out += '[';
      out += NumberText(a);
      out += ", ";
      out += NumberText(b);
      out += ']';
    } else if (k == 0 || !(a == 1 || a == -1)) {
      out += MagnitudeText(a);
    }
    if (k >= 1) out += 's';
    if (k >= 2) {
      out += '^';
      out += std::to_string(k);
    }
  }
  return out.empty() ? "0" : out;
}

std::string UncertainText(const UncertainPolynomial& u) {
  const auto& c = u.ascending;
  return PolynomialText(
      u.degree(), [&](int k) -> const Rational& { return c[static_cast<std::size_t>(k)].lo; },
      [&](int k) -> const Rational& { return c[static_cast<std::size_t>(k)].hi; });
}

std::string ExactText(const Polynomial& p) {
  const auto& c = p.coefficients();
  const auto at = [&](int k) -> const Rational& { return c[static_cast<std::size_t>(k)]; };
  return PolynomialText(p.degree(), at, at);
}

// "a/b", each side in parentheses when it has more than one term.
std::string Ratio(const std::string& numerator, const std::string& denominator) {
  const auto side = [](const std::string& x) { return x.find(' ') == std::string::npos ? x : "(" + x + ")"; };
  return side(numerator) + "/" + side(denominator);
}

bool Inside(const Rational& x, const CoefficientRange& c) { return c.lo <= x && x <= c.hi; }

std::string RangeText(const CoefficientRange& c) {
  return c.is_exact() ? NumberText(c.lo) : "[" + NumberText(c.lo) + ", " + NumberText(c.hi) + "]";
}

// The coefficients of `nominal` outside the ranges of `plant` (both ascending, of one degree), as
// "s^k: x is outside [lo, hi]"; `reversed` reads the plant's list the other way round.
std::vector<std::string> Outside(const std::vector<CoefficientRange>& plant, const Polynomial& nominal, bool reversed) {
  std::vector<std::string> out;
  const auto& a = nominal.coefficients();
  const std::size_t n = a.size();
  for (std::size_t k = 0; k < n; ++k) {
    const CoefficientRange& c = plant[reversed ? n - 1 - k : k];
    if (Inside(a[k], c)) continue;
    out.push_back((k == 0 ? std::string("the constant") : "s^" + std::to_string(k)) + ": " + NumberText(a[k]) +
                  " is outside " + RangeText(c));
  }
  return out;
}

std::string Join(const std::vector<std::string>& parts) {
  std::string out;
  for (const auto& p : parts) out += (out.empty() ? "" : "; ") + p;
  return out;
}

}  // namespace

ProblemAsRead AsRead(const DobProblem& p) {
  ProblemAsRead out;
  out.plant = Ratio(UncertainText(p.plant.numerator), UncertainText(p.plant.denominator));
  out.nominal = Ratio(ExactText(p.nominal.numerator), ExactText(p.nominal.denominator));
  out.controller = Ratio(ExactText(p.controller.numerator), ExactText(p.controller.denominator));
  const int n = p.dob.order;
  const std::string qn = PowerText(n, "g0");
  if (p.dob.denominator.empty()) {  // the binomial filter
    out.dob = n == 1 ? "g0/(s + g0)" : qn + "/(s + g0)^" + std::to_string(n);
    return out;
  }
  // Qd = Σ_k c_k·g0^(n−k)·s^k: each term with its power of g0 written beside the power of s.
  const std::vector<Rational> c = p.dob.NormalisedDenominator();
  std::string qd;
  for (int k = n; k >= 0; --k) {
    const Rational& ck = c[static_cast<std::size_t>(k)];
    if (ck == 0) continue;
    std::string term = ck == 1 ? "" : MagnitudeText(ck);
    const std::string g = PowerText(n - k, "g0"), s = PowerText(k, "s");
    term += g + (g.empty() || s.empty() ? "" : " ") + s;
    qd += qd.empty() ? (ck < 0 ? "-" : "") : (ck < 0 ? " - " : " + ");
    qd += term;
  }
  out.dob = qn + "/(" + qd + ")";
  return out;
}

std::vector<std::string> ReadingWarnings(const DobProblem& p) {
  std::vector<std::string> out;
  struct Pair {
    const char* name;  // "denominator"
    const std::vector<CoefficientRange>& plant;
    const Polynomial& nominal;
  };
  for (const Pair& x : {Pair{"numerator", p.plant.numerator.ascending, p.nominal.numerator},
                        Pair{"denominator", p.plant.denominator.ascending, p.nominal.denominator}}) {
    const int plant_degree = static_cast<int>(x.plant.size()) - 1;
    if (plant_degree != x.nominal.degree()) {
      out.push_back(std::string("the plant's ") + x.name + " has degree " + std::to_string(plant_degree) +
                    " and the nominal model's degree " + std::to_string(x.nominal.degree()) +
                    ": the nominal model is usually a member of the plant's family");
      continue;
    }
    const std::vector<std::string> outside = Outside(x.plant, x.nominal, false);
    if (outside.empty()) continue;
    if (Outside(x.plant, x.nominal, true).empty()) {
      out.push_back(std::string("the plant's ") + x.name + " fits the nominal model only when its list is "
                    "reversed: coefficients are read in descending powers of s (as MATLAB's tf writes them)");
    } else {
      out.push_back(std::string("a nominal ") + x.name + " coefficient lies outside the plant's interval (" +
                    Join(outside) + "): the nominal model is usually a member of the plant's family");
    }
  }
  // A monic polynomial written in ascending powers ends in 1: the nominal numerator and denominator
  // both ending in 1 and neither starting with 1 is the mark of lists written the wrong way round.
  const auto ends_in_one = [](const Polynomial& q) {
    return q.degree() >= 1 && q.coefficients().front() == 1 && q.coefficients().back() != 1;
  };
  if (ends_in_one(p.nominal.denominator) && ends_in_one(p.nominal.numerator)) {
    out.push_back("the nominal model's polynomials end in 1 and do not start with 1, as monic polynomials written in "
                  "ascending powers of s do: coefficients are read in descending powers (as MATLAB's tf writes "
                  "them); reverse every list if you wrote them ascending");
  }
  return out;
}

}  // namespace dob
