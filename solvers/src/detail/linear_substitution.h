// Linear changes of one variable: what maps a free parameter's range [a, b] onto the (0, ∞)
// axis the exact stable-set solvers work on, and maps their endpoints back.
//
// POST /v1/family (solvers/family_analysis.h) lets the free parameter g range over any closed
// [a, b] (either end may be unbounded); the solvers decide g0 > 0 only. With a finite, the
// family is analysed in t = g − a (g = a + t); with only b finite in t = b − g (g = b − t);
// with neither, in g = t and g = −t. Each such map is x ← offset + scale·x on one variable of a
// MultiPolynomial, and its inverse on the algebraic endpoints found in t.
//
// Conventions: everything is exact (rational arithmetic, no doubles); `scale` is a non-zero
// rational. Univariate polynomials are ascending (polynomial/polynomial.h). No failure modes
// beyond the stated preconditions (asserted).
#pragma once

#include "polynomial/algebraic_number.h"
#include "polynomial/multi_polynomial.h"
#include "polynomial/polynomial.h"

namespace dob {

// p(offset + scale·x), by Horner's rule in Polynomial arithmetic. Cost O(deg²) rational
// operations.
Polynomial ComposeLinear(const Polynomial& p, const Rational& offset, const Rational& scale);

// p with variable `variable` replaced by offset + scale·x_variable (every other variable
// untouched; the layout is kept). Requires 0 <= variable < p.num_variables(). Cost: one
// ComposeLinear per group of terms that agree outside `variable` (MultiPolynomial::CollectIn).
MultiPolynomial SubstituteLinear(const MultiPolynomial& p, int variable, const Rational& offset,
                                 const Rational& scale);

// The algebraic number offset + scale·x (scale != 0). Its defining polynomial is
// q(y) = p((y − offset)/scale), square-free because p is, and its isolating interval is the
// image of x's (the ends swap when scale < 0); the AlgebraicNumber constructor makes q
// primitive with a positive leading coefficient. A rational x stays rational. Cost: one
// ComposeLinear of the defining polynomial.
AlgebraicNumber LinearImage(const AlgebraicNumber& x, const Rational& offset, const Rational& scale);

// The simplest rational (smallest denominator, then smallest absolute value) in the open
// interval (lo, hi); a missing end is unbounded. Requires lo < hi when both are given. Used to
// pick a readable sample such as 2 or 1/2 rather than a long dyadic fraction. Cost: one step
// per partial quotient of the continued fractions of the ends.
Rational SimplestRationalBetween(const Rational* lo, const Rational* hi);

}  // namespace dob
