// Exact parsing of coefficient expressions such as "3 + q1 - q2 + 2*q3", "(1/5)*g^2 - 3e-2*q1*g"
// or "2*(q1 + 1)^3" into a MultiPolynomial (for the coefficients of POST /v1/family).
//
// Conventions: numbers are read exactly as ParseRational reads them ("0.2" is 1/5, "3e-2" is
// 3/100), never through a double; the result is expanded and canonical (MultiPolynomial keeps
// no zero terms, so "q1 - q1" is the zero polynomial). Offsets in messages are 0-based byte
// offsets into the text (the grammar is ASCII; any other byte is an unexpected character).
// Failures are a Status (InvalidArgument for what is not a well-formed polynomial expression,
// LimitExceeded for the limits below), never an exception; the Status has no field pointer, the
// caller adds it (Status::WithFieldPrefix). The text is untrusted: every limit is checked
// before the work it bounds is done (term counts, degrees and coefficient sizes are estimated
// from above before each product), so a hostile expression fails fast instead of consuming
// memory or time, and nesting is refused before it can exhaust the stack.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "base/deadline.h"
#include "polynomial/multi_polynomial.h"
#include "polynomial/rational.h"
#include "base/status.h"

namespace dob {

struct ExpressionLimits {
  // Longest text accepted, in characters (docs/api.md: expressions ≤ 10,000 characters).
  std::size_t max_length = 10000;
  // Deepest nesting of parentheses and unary signs: "-(-(q1))" has depth 4. Bounds recursion
  // (a few stack frames per level).
  int max_depth = 64;
  // Largest exponent after "^", for every literal and for every value of a tower ("2^3^2" is
  // 2^9: 3, 2 and 9 must all be within the limit).
  int max_power = 64;
  // Most terms of the result and of every intermediate result. A product or power is refused
  // when an upper bound of its term count (from term counts, degree ranges and the number of
  // monomials of its total degree) exceeds the limit, before it is computed:
  // "(q1+q2+q3+q4+q5)^64" (up to 814,385 terms) fails at once.
  std::size_t max_terms = 10000;
  // Largest total degree (sum of the exponents) of any term of any intermediate result;
  // "((q1^64)^64)^64" is a single term but is refused. Also keeps exponents far from overflow.
  int max_degree = 256;
  // Largest size of any coefficient, in bits of numerator plus denominator (4096 bits is about
  // 1,230 decimal digits: "1e400^3" is accepted, "1e400^4" refused). Checked on every literal and sum, and as an
  // upper bound before each product or power (the bound puts each operand over the lcm of its
  // denominators, so factors mixing many unrelated large denominators are refused early).
  // Bounds memory: about max_terms times this size.
  std::size_t max_coefficient_bits = 4096;
  // Budget of the whole expansion, in work units of roughly 0.1-0.3 µs: multiplying an m-term
  // by an n-term polynomial whose coefficients take at most a and b 64-bit words costs
  // (m·n + m + n)·(1 + a·b/32) units, adding n terms costs n. Checked with the same upper
  // bounds before each product and power (a power is checked as a whole before its first
  // step). The default allows about 0.3 s of CPU at most; ordinary coefficient expressions use
  // tens of units, "(q1+q2+q3+q4+q5+1)^13" (8,568 terms) about 140,000.
  std::uint64_t max_work = 1'000'000;
  // Limits for each numeric literal (exponent of scientific notation, length).
  RationalParseLimits number;
};

// Parses `text` into a MultiPolynomial with names.size() variables, variable i named names[i].
//
// Grammar (whitespace is ignored between tokens):
//   expression := term (("+" | "-") term)*
//   term       := signed (("*" | "/") signed)*           left-associative: "8/2/2" is 2
//   signed     := ("+" | "-") signed | power              "-q1^2" is -(q1^2)
//   power      := factor ("^" exponent)?
//   exponent   := digits ("^" exponent)?                  right-associative: "2^3^2" is 512
//   factor     := number | name | "(" expression ")"
// A number is a decimal with optional fraction and exponent, read exactly ("12", "0.2", ".5",
// "3e-2", "1.5E+3"); a fraction is written as a division ("1/3"). A name is
// [A-Za-z_][A-Za-z0-9_]* and must be one of `names`. An exponent is a non-negative integer
// literal (digits only: "q1^-1", "q1^1.5", "q1^(2)" and "q1^2e1" are refused); x^0 is 1 for
// every x. The divisor of "/" must be a non-zero constant (sub)expression ("q1/(2+1)" is fine,
// "1/q1" and "1/(q1-q1)" are refused): the result stays a polynomial. Implicit multiplication
// ("2q1", "2 q1", "(q1)(q2)") is refused. A sign may follow an operator ("2*-q1", "q1--q2").
//
// `names` must be distinct identifiers (otherwise InvalidArgument naming the bad entry); it may
// be empty (only constant expressions then parse).
//
// Errors name what is wrong and where, e.g. `unknown name "q4" at offset 7; known: q1, q2, q3`,
// `expected an operand after "+" at offset 5, found the end of the text`,
// `missing operator before "q1" at offset 1: implicit multiplication is not allowed, write
// "2*q1"`, `division by the non-constant "q1" at offset 2: ...`, `unbalanced parentheses: "("
// at offset 0 is not closed`. InvalidArgument: empty text, unexpected character, malformed
// number, unknown name, missing operand or operator, unbalanced parentheses, bad exponent,
// division by a non-constant or by zero, bad `names`. LimitExceeded: any field of `limits`
// (the text length is checked first, before anything is read).
//
// Cost: linear in the text plus the expansion, which the limits bound: at most
// limits.max_work units of arithmetic and about max_terms·(max_coefficient_bits/8 +
// 4·names.size() + 100) bytes per live intermediate result (measured peak for a hostile
// 10,000-character text at the defaults: under 40 MB).
//
// `work_spent` (optional, in/out) shares limits.max_work among several expressions, e.g. all
// those of one request: the parse starts with *work_spent units already used, fails when the
// total would pass the limit, and adds what it used (also when it fails).
//
// `deadline` (the request's, base/deadline.h) is looked at before every sum and product,
// and between the slices of a large product (each a few milliseconds): DeadlineExceeded within
// one slice of its passing.
StatusOr<MultiPolynomial> ParseExpression(std::string_view text, const std::vector<std::string>& names,
                                          const ExpressionLimits& limits = {}, std::uint64_t* work_spent = nullptr,
                                          const Deadline& deadline = Deadline::Never());

}  // namespace dob
