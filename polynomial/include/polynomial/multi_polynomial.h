// Sparse multivariate polynomials over Q with a fixed number of variables.
//
// Used to build characteristic polynomials symbolically: variable 0 is s, variable 1 is the DOb
// bandwidth g0, variables 2.. are the uncertain parameters (core/family.h fixes that layout;
// this type only knows indices). Terms are kept in a map from exponent vector to a non-zero
// coefficient, so the zero polynomial has no terms and equality is structural.
#pragma once

#include <boost/container/small_vector.hpp>

#include <map>
#include <string>
#include <vector>

#include "polynomial/polynomial.h"

namespace dob {

class MultiPolynomial {
 public:
  // One entry per variable. Held inline up to 16 variables (s, g0 and 14 parameters: beyond
  // every default limit) so that a term's key costs no allocation; longer ones spill to the heap.
  using Exponents = boost::container::small_vector<int, 16>;

  explicit MultiPolynomial(int num_variables = 0) : num_variables_(num_variables) {}
  static MultiPolynomial Constant(int num_variables, const Rational& c);
  static MultiPolynomial Variable(int num_variables, int index);  // x_index
  // c·x^e for an exponent vector e of size num_variables.
  static MultiPolynomial Monomial(const Exponents& e, const Rational& c);
  // Embeds a univariate polynomial in variable `index`.
  static MultiPolynomial FromUnivariate(int num_variables, int index, const Polynomial& p);

  int num_variables() const { return num_variables_; }
  bool is_zero() const { return terms_.empty(); }
  const std::map<Exponents, Rational>& terms() const { return terms_; }
  int DegreeIn(int variable) const;  // -1 for the zero polynomial

  // Adds c·x^e (e of size num_variables()), in place: no temporary polynomial. O(log terms).
  void AddTerm(const Exponents& e, const Rational& c);
  MultiPolynomial& operator+=(const MultiPolynomial& other);
  MultiPolynomial& operator-=(const MultiPolynomial& other);
  MultiPolynomial& operator*=(const Rational& c);
  friend MultiPolynomial operator+(MultiPolynomial a, const MultiPolynomial& b) { return a += b; }
  friend MultiPolynomial operator-(MultiPolynomial a, const MultiPolynomial& b) { return a -= b; }
  friend MultiPolynomial operator*(const MultiPolynomial& a, const MultiPolynomial& b);
  friend MultiPolynomial operator*(MultiPolynomial a, const Rational& c) { return a *= c; }
  friend bool operator==(const MultiPolynomial& a, const MultiPolynomial& b) {
    return a.num_variables_ == b.num_variables_ && a.terms_ == b.terms_;
  }

  // Coefficients in ascending powers of `variable`; each keeps the same variable layout with
  // that variable's exponent zero. Cost O(terms·log terms); from an rvalue the terms move over
  // (no coefficient is copied, no term allocated), the const form splits a copy.
  std::vector<MultiPolynomial> CoefficientsIn(int variable) const&;
  std::vector<MultiPolynomial> CoefficientsIn(int variable) &&;

  // Groups the terms by the exponents of every variable except `variable` and returns, for
  // each group, the univariate polynomial in `variable` (key: exponents with that entry 0).
  std::map<Exponents, Polynomial> CollectIn(int variable) const;

  // Substitutes exact values for the variables whose entries in `values` are set; the result
  // keeps the layout. `values.size()` must equal num_variables().
  MultiPolynomial Substitute(const std::vector<const Rational*>& values) const;

  // Readable form, e.g. "alpha1 + g0", with names[i] for variable i; terms in descending
  // graded order, rational coefficients as p/q.
  std::string ToString(const std::vector<std::string>& names) const;

  // The univariate polynomial in `variable`, provided no other variable occurs (asserted).
  Polynomial ToUnivariate(int variable) const;

 private:
  int num_variables_;
  std::map<Exponents, Rational> terms_;
};

}  // namespace dob
