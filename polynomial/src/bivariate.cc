#include "polynomial/bivariate.h"

#include <algorithm>

#include "polynomial/hurwitz.h"

namespace dob {
namespace {

// f from its values f(0), …, f(N), an integer polynomial of degree ≤ N, exactly and in integers:
// the divided differences at consecutive integers, Δ^k f(i)/k!, are integers for such an f, so
// each pass divides exactly by k; the Newton form Σ b_k·x(x−1)…(x−k+1) is then expanded by
// Horner's rule. False once `deadline` has expired (looked at once per pass, O(N) operations).
bool InterpolateExactly(std::vector<Integer> v, std::vector<Integer>& out, const Deadline& deadline) {
  const std::size_t last = v.size() - 1;
  for (std::size_t level = 1; level <= last; ++level) {
    if (deadline.expired()) return false;
    for (std::size_t i = last; i >= level; --i) {
      mpz_sub(v[i].get_mpz_t(), v[i].get_mpz_t(), v[i - 1].get_mpz_t());
      mpz_divexact_ui(v[i].get_mpz_t(), v[i].get_mpz_t(), level);
    }
  }
  out.assign(1, v[last]);
  out.reserve(last + 1);
  Integer t;
  for (std::size_t i = last; i-- > 0;) {
    if (deadline.expired()) return false;
    // out ← (x − i)·out + b_i, in place from the top: out[c] ← out[c−1] − i·out[c].
    out.emplace_back(0);
    for (std::size_t c = out.size() - 1; c >= 1; --c) {
      mpz_mul_ui(t.get_mpz_t(), out[c].get_mpz_t(), i);
      mpz_sub(out[c].get_mpz_t(), out[c - 1].get_mpz_t(), t.get_mpz_t());
    }
    mpz_mul_ui(out[0].get_mpz_t(), out[0].get_mpz_t(), i);
    mpz_sub(out[0].get_mpz_t(), v[i].get_mpz_t(), out[0].get_mpz_t());
  }
  while (out.size() > 1 && out.back() == 0) out.pop_back();
  if (out.size() == 1 && out[0] == 0) out.clear();
  return true;
}

// The Sylvester-type matrix of the subresultant S_j of f (formal degree m) and g (formal degree
// m − 1), at one point: rows κ^(m−j−2)·f, …, f and κ^(m−j−1)·g, …, g in the basis κ^(2m−j−2), …,
// κ^(j+1), then κ^l (the column of S_j's coefficient of κ^l). j = 0, l = 0 is the Sylvester
// matrix itself: the resultant.
std::vector<std::vector<Integer>> SylvesterMatrix(const std::vector<Integer>& f, const std::vector<Integer>& g, int j,
                                                  int l) {
  const int m = static_cast<int>(f.size()) - 1;
  const int size = 2 * m - 1 - 2 * j;
  std::vector<std::vector<Integer>> out(static_cast<std::size_t>(size), std::vector<Integer>(static_cast<std::size_t>(size)));
  const auto power_of_column = [&](int column) { return column < size - 1 ? 2 * m - j - 2 - column : l; };
  for (int row = 0; row < size; ++row) {
    const bool of_f = row < m - j - 1;
    const std::vector<Integer>& h = of_f ? f : g;
    const int shift = of_f ? m - j - 2 - row : 2 * m - 2 * j - 2 - row;
    for (int column = 0; column < size; ++column) {
      const int k = power_of_column(column) - shift;
      if (k >= 0 && k < static_cast<int>(h.size())) {
        out[static_cast<std::size_t>(row)][static_cast<std::size_t>(column)] = h[static_cast<std::size_t>(k)];
      }
    }
  }
  return out;
}

}  // namespace

BivariatePolynomial::BivariatePolynomial(std::vector<Polynomial> ascending_in_y)
    : coefficients_(std::move(ascending_in_y)) {
  while (!coefficients_.empty() && coefficients_.back().is_zero()) coefficients_.pop_back();
}

Polynomial BivariatePolynomial::AtY(const Rational& y) const {
  Polynomial value;
  for (auto it = coefficients_.rbegin(); it != coefficients_.rend(); ++it) value = value * y + *it;
  return value;
}

Polynomial BivariatePolynomial::AtX(const Rational& x) const {
  std::vector<Rational> a;
  a.reserve(coefficients_.size());
  for (const auto& c : coefficients_) a.push_back(c.Evaluate(x));
  return Polynomial(std::move(a));
}

BivariatePolynomial BivariatePolynomial::DerivativeInY() const {
  std::vector<Polynomial> d;
  for (std::size_t k = 1; k < coefficients_.size(); ++k) d.push_back(coefficients_[k] * Rational(static_cast<long>(k)));
  return BivariatePolynomial(std::move(d));
}

BivariatePolynomial BivariatePolynomial::InY(const Polynomial& p) {
  std::vector<Polynomial> c;
  c.reserve(p.coefficients().size());
  for (const Rational& a : p.coefficients()) c.push_back(Polynomial::Constant(a));
  return BivariatePolynomial(std::move(c));
}

BivariatePolynomial BivariatePolynomial::InX(const Polynomial& p) { return BivariatePolynomial({p}); }

BivariatePolynomial operator+(const BivariatePolynomial& a, const BivariatePolynomial& b) {
  std::vector<Polynomial> c = a.coefficients_;
  if (c.size() < b.coefficients_.size()) c.resize(b.coefficients_.size());
  for (std::size_t k = 0; k < b.coefficients_.size(); ++k) c[k] += b.coefficients_[k];
  return BivariatePolynomial(std::move(c));
}

BivariatePolynomial operator-(const BivariatePolynomial& a, const BivariatePolynomial& b) {
  std::vector<Polynomial> c = a.coefficients_;
  if (c.size() < b.coefficients_.size()) c.resize(b.coefficients_.size());
  for (std::size_t k = 0; k < b.coefficients_.size(); ++k) c[k] -= b.coefficients_[k];
  return BivariatePolynomial(std::move(c));
}

BivariatePolynomial operator*(const BivariatePolynomial& a, const BivariatePolynomial& b) {
  if (a.is_zero() || b.is_zero()) return {};
  std::vector<Polynomial> c(a.coefficients_.size() + b.coefficients_.size() - 1);
  for (std::size_t i = 0; i < a.coefficients_.size(); ++i) {
    if (a.coefficients_[i].is_zero()) continue;
    for (std::size_t j = 0; j < b.coefficients_.size(); ++j) {
      if (!b.coefficients_[j].is_zero()) c[i + j] += a.coefficients_[i] * b.coefficients_[j];
    }
  }
  return BivariatePolynomial(std::move(c));
}

StatusOr<BivariatePolynomial> BivariatePolynomial::InterpolateInY(const std::vector<Polynomial>& values,
                                                                      const Deadline& deadline) {
  constexpr const char* kStage = "the interpolation of an edge's Hurwitz determinant";
  const std::size_t n = values.size();
  std::vector<Polynomial> divided = values;
  for (std::size_t level = 1; level < n; ++level) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    for (std::size_t i = n - 1; i >= level; --i) {
      divided[i] = (divided[i] - divided[i - 1]) * Rational(1, static_cast<long>(level));
    }
  }
  // Σ divided[i]·∏_{j<i}(κ − j), accumulated by Horner in κ.
  std::vector<Polynomial> result;  // ascending in κ
  for (std::size_t i = n; i-- > 0;) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    // result = result·(κ − i) + divided[i]
    std::vector<Polynomial> next(result.size() + 1);
    for (std::size_t k = 0; k < result.size(); ++k) {
      next[k + 1] += result[k];
      next[k] -= result[k] * Rational(static_cast<long>(i));
    }
    next[0] += divided[i];
    result = std::move(next);
  }
  return BivariatePolynomial(std::move(result));
}

StatusOr<ContentAndPrimitivePart> ContentAndPrimitivePartInY(const BivariatePolynomial& p, const Deadline& deadline) {
  constexpr const char* kStage = "the content of an edge's Hurwitz determinant";
  Polynomial content;
  for (const auto& c : p.coefficients()) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    content = Gcd(content, c);
  }
  if (content.is_zero()) return ContentAndPrimitivePart{};
  std::vector<Polynomial> primitive;
  for (const auto& c : p.coefficients()) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    primitive.push_back(DivideWithRemainder(c, content).quotient);
  }
  return ContentAndPrimitivePart{std::move(content), BivariatePolynomial(std::move(primitive))};
}

StatusOr<EliminationOfY> EliminateY(const BivariatePolynomial& p, const Deadline& deadline) {
  constexpr const char* kStage = "the elimination of κ from an edge's Hurwitz determinant";
  const int m = p.degree_in_y();
  if (m < 2) return InternalError("elimination in κ needs κ-degree >= 2");
  // p times a positive integer, with integer coefficients, each padded to the degree d in g.
  int d = 0;
  Integer lcm = 1;
  for (const auto& c : p.coefficients()) {
    d = std::max(d, c.degree());
    for (const auto& q : c.coefficients()) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), q.get_den_mpz_t());
  }
  std::vector<std::vector<Integer>> scaled(p.coefficients().size(), std::vector<Integer>(static_cast<std::size_t>(d) + 1));
  for (std::size_t k = 0; k < scaled.size(); ++k) {
    const std::vector<Rational>& c = p.coefficients()[k].coefficients();
    for (std::size_t i = 0; i < c.size(); ++i) ScaleToInteger(scaled[k][i], c[i], lcm);
  }
  // Values at g = 0, 1, …, N: the resultant has degree ≤ (2m − 1)·d in g (its matrix has
  // 2m − 1 rows of entries of degree ≤ d), the subresultant's coefficients ≤ (2m − 3)·d.
  DOB_ASSIGN_OR_RETURN(const std::vector<std::vector<Integer>> values, ValuesAtNodes(scaled, 2 * m - 1, d, deadline));
  const std::size_t nodes = values.front().size();
  std::vector<Integer> resultant(nodes), s0(nodes), s1(nodes);
  std::vector<Integer> f(static_cast<std::size_t>(m) + 1), g(static_cast<std::size_t>(m));
  for (std::size_t x = 0; x < nodes; ++x) {
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    for (int k = 0; k <= m; ++k) f[static_cast<std::size_t>(k)] = values[static_cast<std::size_t>(k)][x];
    for (int k = 0; k < m; ++k) g[static_cast<std::size_t>(k)] = f[static_cast<std::size_t>(k) + 1] * (k + 1);  // ∂/∂κ
    DOB_ASSIGN_OR_RETURN(resultant[x], IntegerDeterminant(SylvesterMatrix(f, g, 0, 0), deadline));
    DOB_ASSIGN_OR_RETURN(s0[x], IntegerDeterminant(SylvesterMatrix(f, g, 1, 0), deadline));
    DOB_ASSIGN_OR_RETURN(s1[x], IntegerDeterminant(SylvesterMatrix(f, g, 1, 1), deadline));
  }
  EliminationOfY out;
  std::vector<Integer> c;
  const std::pair<std::vector<Integer>*, Polynomial*> results[] = {
      {&resultant, &out.resultant}, {&s0, &out.s0}, {&s1, &out.s1}};
  for (const auto& [from, to] : results) {
    if (!InterpolateExactly(std::move(*from), c, deadline)) return deadline.Check(kStage);
    *to = FromIntegerCoefficients(c);
  }
  return out;
}

}  // namespace dob
