// The inner- and outer-loop characteristic-polynomial families of a DOb-based loop.
//
// With G = N/D, Gn = Nn/Dn, C = Cn/Cd (lowest terms) and Q = Qn/Qd = g0^n/(s+g0)^n (or the
// custom denominator of DobFilter)
// (docs/ARCHITECTURE.md §3, clearing the denominators of eq. 3.5 and 3.7):
//   inner  P_i = Nn·D·(Qd − Qn) + N·Dn·Qn
//   outer  P_o = Cd·P_i + N·Nn·Cn·Qd
// A factor shared by every member (e.g. Nn when N = Nn is known) is split off, checked for
// stability on its own and reported; the rest is the family that is analysed. Uncertain plant
// coefficients become parameters named after their place in G: alpha_k multiplies s^k in D,
// beta_k multiplies s^k in N (the dissertation's eq. 3.16 names).
#pragma once

#include <string>
#include <vector>

#include "core/family.h"
#include "core/model.h"

namespace dob {

struct LoopFamily {
  Loop loop = Loop::kInner;
  Polynomial common_factor;           // monic in s; the constant 1 when there is none
  bool common_factor_hurwitz = true;  // a non-Hurwitz shared factor makes every member unstable
  PolynomialFamily reduced;           // the characteristic polynomial without that factor
};

struct DobLoops {
  LoopFamily inner, outer;
  Controller controller;                    // C in lowest terms, denominator monic
  bool nominal_numerator_hurwitz = true;    // Nn Hurwitz: required for internal stability
  bool nominal_denominator_hurwitz = true;  // Dn Hurwitz: the inner loop can be robustly stable
  std::vector<std::string> warnings;        // e.g. Q/Gn not realisable, controller reduced
};

// Builds both families. Expects a problem that passed ValidateProblem. Cost: a handful of
// multivariate products, O((deg·terms)^2) rational operations.
DobLoops BuildLoopFamilies(const DobProblem& problem);

}  // namespace dob
