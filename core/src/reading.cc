#include "core/reading.h"

#include <algorithm>

namespace dob {
namespace {

// Exact text of a rational: a finite decimal when the denominator is 2^a·5^b, else "p/q".
std::string NumberText(const Rational& q) {
  Integer d = q.get_den();
  int twos = 0, fives = 0;
  while (mpz_divisible_ui_p(d.get_mpz_t(), 2) != 0) d /= 2, ++twos;
  while (mpz_divisible_ui_p(d.get_mpz_t(), 5) != 0) d /= 5, ++fives;
  if (d != 1) return ToString(q);
  const int digits = std::max(twos, fives);
  return digits == 0 ? ToString(q) : ToDecimal(q, digits);
}

// One coefficient as text, without its sign when it is exact (the caller writes the sign).
struct Term {
  std::string magnitude;  // "9", "[0.2, 8]"
  bool negative = false;
  bool unit = false;      // exact ±1: the power of s stands alone
};

Term TermOf(const CoefficientRange& c) {
  if (!c.is_exact()) return {"[" + NumberText(c.lo) + ", " + NumberText(c.hi) + "]", false, false};
  return {NumberText(abs(c.lo)), c.lo < 0, abs(c.lo) == 1};
}

std::string PowerText(int k, const std::string& variable) {
  return k == 0 ? "" : k == 1 ? variable : variable + "^" + std::to_string(k);
}

// Σ terms in descending powers of s, zero coefficients left out.
std::string PolynomialText(const std::vector<CoefficientRange>& ascending, const std::string& s = "s") {
  std::string out;
  for (int k = static_cast<int>(ascending.size()) - 1; k >= 0; --k) {
    const CoefficientRange& c = ascending[static_cast<std::size_t>(k)];
    if (c.is_exact() && c.lo == 0) continue;
    const Term t = TermOf(c);
    out += out.empty() ? (t.negative ? "-" : "") : (t.negative ? " - " : " + ");
    if (!t.unit || k == 0) out += t.magnitude;
    out += PowerText(k, s);
  }
  return out.empty() ? "0" : out;
}

std::vector<CoefficientRange> Exact(const Polynomial& p) {
  std::vector<CoefficientRange> out;
  for (int k = 0; k <= p.degree(); ++k) out.push_back({p.coefficient(k), p.coefficient(k)});
  return out;
}

// "a/b", each side in parentheses when it has more than one term.
std::string Ratio(const std::string& numerator, const std::string& denominator) {
  const auto side = [](const std::string& x) { return x.find(' ') == std::string::npos ? x : "(" + x + ")"; };
  return side(numerator) + "/" + side(denominator);
}

bool Inside(const Rational& x, const CoefficientRange& c) { return c.lo <= x && x <= c.hi; }

// The coefficients of `nominal` (ascending) outside the ranges of `plant` as "s^k: x ∉ [lo, hi]".
std::vector<std::string> Outside(const std::vector<CoefficientRange>& plant, const Polynomial& nominal) {
  std::vector<std::string> out;
  for (int k = 0; k <= nominal.degree(); ++k) {
    const CoefficientRange& c = plant[static_cast<std::size_t>(k)];
    if (Inside(nominal.coefficient(k), c)) continue;
    out.push_back((k == 0 ? std::string("the constant") : "s^" + std::to_string(k)) + ": " +
                  NumberText(nominal.coefficient(k)) + " is outside " + TermOf(c).magnitude);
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
  out.plant = Ratio(PolynomialText(p.plant.numerator.ascending), PolynomialText(p.plant.denominator.ascending));
  out.nominal = Ratio(PolynomialText(Exact(p.nominal.numerator)), PolynomialText(Exact(p.nominal.denominator)));
  out.controller = Ratio(PolynomialText(Exact(p.controller.numerator)), PolynomialText(Exact(p.controller.denominator)));
  // Qd = Σ_k c_k·g0^(n−k)·s^k: each term with its power of g0 written beside the power of s.
  const std::vector<Rational> c = p.dob.NormalisedDenominator();
  const int n = p.dob.order;
  std::string qd;
  for (int k = n; k >= 0; --k) {
    const Rational& ck = c[static_cast<std::size_t>(k)];
    if (ck == 0) continue;
    std::string term = ck == 1 ? "" : NumberText(abs(ck));
    const std::string g = PowerText(n - k, "g0"), s = PowerText(k, "s");
    term += g + (g.empty() || s.empty() ? "" : " ") + s;
    qd += qd.empty() ? (ck < 0 ? "-" : "") : (ck < 0 ? " - " : " + ");
    qd += term;
  }
  const std::string qn = PowerText(n, "g0");
  out.dob = p.dob.denominator.empty() && n > 1 ? qn + "/(s + g0)^" + std::to_string(n) : qn + "/(" + qd + ")";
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
    const std::vector<std::string> outside = Outside(x.plant, x.nominal);
    if (outside.empty()) continue;
    std::vector<CoefficientRange> reversed(x.plant.rbegin(), x.plant.rend());
    if (Outside(reversed, x.nominal).empty()) {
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
    return q.degree() >= 1 && q.coefficient(0) == 1 && q.leading() != 1;
  };
  if (ends_in_one(p.nominal.denominator) && ends_in_one(p.nominal.numerator)) {
    out.push_back("the nominal model's polynomials end in 1 and do not start with 1, as monic polynomials written in "
                  "ascending powers of s do: coefficients are read in descending powers (as MATLAB's tf writes "
                  "them); reverse every list if you wrote them ascending");
  }
  return out;
}

}  // namespace dob
