// The nominal DOb loop's transfer functions as functions of s and of the bandwidth g0, exactly:
// what the frequency-domain constraints of the bandwidth window bound (docs/window.md §1).
//
// Conventions: a TransferInG0 is numerator/denominator, each a BivariatePolynomial with x = g0
// and y = s (ascending in s; each coefficient a polynomial in g0). Nothing is reduced: a common
// factor of numerator and denominator is kept (the gain on the imaginary axis is the same, and
// internal stability is decided on the loop's characteristic polynomial, core/loop.h, never on a
// transfer function's denominator).
//
// With G = Gn(1 + ΔW) and Q = g0^n/Qd (core/model.h DobFilter), the loop that Δ sees has
//   inner loop:  S = 1 − Q,                T = Q;
//   outer loop:  S = (1 − Q)/(1 + Gn·C),   T = (Q + Gn·C)/(1 + Gn·C),
// derived in docs/window.md §1, with the noise-to-control transfer U. C is taken in lowest terms, as core/loop.h takes it.
#pragma once

#include "core/model.h"
#include "polynomial/bivariate.h"

namespace dob {

struct TransferInG0 {
  BivariatePolynomial numerator, denominator;
};

struct LoopTransfers {
  TransferInG0 sensitivity;               // S
  TransferInG0 complementary_sensitivity;  // T
  // U: from sensor noise (added to the measured y) to the control u. Inner loop Q/Gn; outer
  // loop (C + Q/Gn)/(1 + Gn·C) (docs/window.md §1). Improper when the DOb order is below the
  // nominal model's relative degree, or with C's derivative term in the outer loop.
  TransferInG0 noise_to_control;
};

// The DOb filter's denominator Qd(s; g0) = Σ a_k g0^(n−k) s^k (a from DobFilter::NormalisedDenominator).
BivariatePolynomial DobDenominator(const DobFilter& dob);

// S and T of `loop` at the nominal plant (G = Gn). Expects a problem that passed ValidateProblem.
// Cost: a few products of polynomials in s and g0.
LoopTransfers NominalLoopTransfers(const DobProblem& problem, Loop loop);

// w·f: the product of a transfer function exact in s (a weight W = numerator/denominator) and f.
TransferInG0 Weighted(const Polynomial& weight_numerator, const Polynomial& weight_denominator, const TransferInG0& f);

// f scaled by the constant c (for ‖S‖∞ < M: S/M).
TransferInG0 Scaled(const TransferInG0& f, const Rational& c);

}  // namespace dob
