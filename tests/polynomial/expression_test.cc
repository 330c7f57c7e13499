// Exact coefficient expressions of polynomial/expression.h. Every expected polynomial is built
// by hand from MultiPolynomial::Variable/Constant, never from the parser's own output.
#include "polynomial/expression.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "tests/deadline_bounds.h"

namespace dob {
namespace {

const std::vector<std::string> kQ = {"q1", "q2", "q3"};

MultiPolynomial Q(int i) { return MultiPolynomial::Variable(3, i - 1); }  // q1, q2, q3
MultiPolynomial C(const Rational& c) { return MultiPolynomial::Constant(3, c); }
MultiPolynomial Zero() { return MultiPolynomial(3); }

MultiPolynomial Parse(const std::string& text, const std::vector<std::string>& names = kQ,
                      const ExpressionLimits& limits = {}) {
  StatusOr<MultiPolynomial> p = ParseExpression(text, names, limits);
  EXPECT_TRUE(p.ok()) << text << ": " << p.status().message();
  return p.ok() ? *p : MultiPolynomial(static_cast<int>(names.size()));
}

Status Error(const std::string& text, const std::vector<std::string>& names = kQ,
             const ExpressionLimits& limits = {}) {
  StatusOr<MultiPolynomial> p = ParseExpression(text, names, limits);
  EXPECT_FALSE(p.ok()) << text << " parsed";
  return p.status();
}

// The message contains `part` (offsets and excerpts are checked this way).
#define EXPECT_ERROR(status, code_, part)                                          \
  do {                                                                             \
    const ::dob::Status s_ = (status);                                             \
    EXPECT_EQ(s_.code(), ::dob::StatusCode::code_) << s_.message();                \
    EXPECT_NE(s_.message().find(part), std::string::npos) << s_.message();         \
  } while (0)

// --- values -----------------------------------------------------------------------------------

TEST(ParseExpressionTest, NumbersAreExact) {
  EXPECT_EQ(Parse("0.2*q1"), Q(1) * Rational(1, 5));
  EXPECT_EQ(Parse("1/3"), C(Rational(1, 3)));
  EXPECT_EQ(Parse("3e-2"), C(Rational(3, 100)));
  EXPECT_EQ(Parse("1.5E+3 + .5 + 7."), C(Rational(3015, 2)));
  EXPECT_EQ(Parse("0.1 + 0.2 - 0.3"), Zero());  // exactly zero: no doubles involved
  EXPECT_EQ(Parse("123456789012345678901234567890*q2"), Q(2) * Rational(Integer("123456789012345678901234567890")));
  // 1e400^3 = 10^1200 exactly (3,987 bits: within the default coefficient limit).
  Integer big;
  mpz_ui_pow_ui(big.get_mpz_t(), 10, 1200);
  EXPECT_EQ(Parse("1e400^3"), C(Rational(big)));
  Integer ten400;
  mpz_ui_pow_ui(ten400.get_mpz_t(), 10, 400);
  EXPECT_EQ(Parse("1e-400*q1"), Q(1) * Rational(Integer(1), ten400));
}

TEST(ParseExpressionTest, ExamplesOfTheFamilyEndpoint) {
  EXPECT_EQ(Parse("3 + q1 - q2 + 2*q3"), C(3) + Q(1) - Q(2) + Q(3) * Rational(2));
  const std::vector<std::string> qg = {"q1", "g"};
  MultiPolynomial q1 = MultiPolynomial::Variable(2, 0), g = MultiPolynomial::Variable(2, 1);
  EXPECT_EQ(Parse("(1/5)*g^2 - 3e-2*q1*g", qg), g * g * Rational(1, 5) - q1 * g * Rational(3, 100));
  // 2(q1 + 1)^3 = 2q1^3 + 6q1^2 + 6q1 + 2
  EXPECT_EQ(Parse("2*(q1 + 1)^3"), Q(1) * Q(1) * Q(1) * Rational(2) + Q(1) * Q(1) * Rational(6) + Q(1) * Rational(6) + C(2));
}

TEST(ParseExpressionTest, PrecedenceAndAssociativity) {
  EXPECT_EQ(Parse("2^3^2"), C(512));  // right-associative: 2^(3^2)
  EXPECT_EQ(Parse("(2^3)^2"), C(64));
  EXPECT_EQ(Parse("-q1^2"), Q(1) * Q(1) * Rational(-1));  // -(q1^2)
  EXPECT_EQ(Parse("(-q1)^2"), Q(1) * Q(1));
  EXPECT_EQ(Parse("-2^2"), C(-4));
  EXPECT_EQ(Parse("q1-q2-q3"), Q(1) - Q(2) - Q(3));  // (q1-q2)-q3
  EXPECT_EQ(Parse("8/2/2"), C(2));                    // (8/2)/2
  EXPECT_EQ(Parse("1 + 2*3"), C(7));
  EXPECT_EQ(Parse("2*3^2"), C(18));
  EXPECT_EQ(Parse("q1*q2/4"), Q(1) * Q(2) * Rational(1, 4));
  EXPECT_EQ(Parse("--q1"), Q(1));
  EXPECT_EQ(Parse("+q1"), Q(1));
  EXPECT_EQ(Parse("2*-q1"), Q(1) * Rational(-2));
  EXPECT_EQ(Parse("q1^0"), C(1));
  EXPECT_EQ(Parse("(q1-q1)^0"), C(1));
  EXPECT_EQ(Parse("q1^2^0"), Q(1));  // q1^(2^0)
  EXPECT_EQ(Parse("q1^1"), Q(1));
}

TEST(ParseExpressionTest, DistributesAndExpands) {
  EXPECT_EQ(Parse("(q1+1)^2"), Q(1) * Q(1) + Q(1) * Rational(2) + C(1));
  EXPECT_EQ(Parse("(q1+q2)*(q1-q2)"), Q(1) * Q(1) - Q(2) * Q(2));
  MultiPolynomial s = Q(1) + Q(2) + Q(3);
  MultiPolynomial cube = Parse("(q1+q2+q3)^3");
  EXPECT_EQ(cube, s * s * s);
  EXPECT_EQ(cube.terms().size(), 10u);
  EXPECT_EQ(Parse("(q1+2)/(1+1)"), Q(1) * Rational(1, 2) + C(1));  // division by a constant subexpression
  EXPECT_EQ(Parse("q1/0.5"), Q(1) * Rational(2));
  EXPECT_EQ(Parse("q3*(q1 - 2*(q2 + 1))"), Q(3) * Q(1) - Q(3) * Q(2) * Rational(2) - Q(3) * Rational(2));
  EXPECT_EQ(Parse("q1^64").terms().size(), 1u);
  EXPECT_EQ(Parse(" \t( q1 +\n1 ) ^ 2 "), Q(1) * Q(1) + Q(1) * Rational(2) + C(1));  // whitespace between tokens
}

TEST(ParseExpressionTest, ZeroResults) {
  for (const char* text : {"q1 - q1", "0", "0*q1", "(q1+1)^2 - q1^2 - 2*q1 - 1", "0^3", "(q1 - q1)*q2"}) {
    MultiPolynomial p = Parse(text);
    EXPECT_TRUE(p.is_zero()) << text;
    EXPECT_EQ(p, Zero()) << text;
  }
}

TEST(ParseExpressionTest, VariablesFollowTheOrderOfNames) {
  const std::vector<std::string> names = {"s", "g0", "alpha_1", "_x"};
  MultiPolynomial expected = MultiPolynomial::Variable(4, 2) * MultiPolynomial::Variable(4, 3) +
                             MultiPolynomial::Variable(4, 0) * Rational(2);
  EXPECT_EQ(Parse("alpha_1*_x + 2*s", names), expected);
  EXPECT_EQ(Parse("7", {}), MultiPolynomial::Constant(0, 7));  // no variables: constants only
}

// --- invalid input: each error class with its offset ------------------------------------------

TEST(ParseExpressionTest, UnknownName) {
  EXPECT_EQ(Error("3 + q1*q4").message(), "unknown name \"q4\" at offset 7; known: q1, q2, q3");
  EXPECT_ERROR(Error("Q1"), kInvalidArgument, "unknown name \"Q1\" at offset 0");  // names are case-sensitive
  EXPECT_ERROR(Error("x", {}), kInvalidArgument, "unknown name \"x\" at offset 0; no variables are defined");
}

TEST(ParseExpressionTest, EmptyText) {
  EXPECT_ERROR(Error(""), kInvalidArgument, "empty expression at offset 0");
  EXPECT_ERROR(Error(" \t\n "), kInvalidArgument, "empty expression");
}

TEST(ParseExpressionTest, DanglingOperator) {
  EXPECT_EQ(Error("q1 + ").message(), "expected an operand after \"+\" at offset 5, found the end of the text");
  EXPECT_ERROR(Error("q1 +"), kInvalidArgument, "expected an operand after \"+\" at offset 4, found the end of the text");
  EXPECT_ERROR(Error("*q1"), kInvalidArgument, "expected an operand at offset 0, found \"*\"");
  EXPECT_ERROR(Error("q1 * / q2"), kInvalidArgument, "expected an operand after \"*\" at offset 5, found \"/\"");
  EXPECT_ERROR(Error("2*(q1 - )"), kInvalidArgument, "expected an operand after \"-\" at offset 8, found \")\"");
  EXPECT_ERROR(Error("-"), kInvalidArgument, "expected an operand after \"-\" at offset 1");
  EXPECT_ERROR(Error("()"), kInvalidArgument, "expected an operand after \"(\" at offset 1, found \")\"");
}

TEST(ParseExpressionTest, UnbalancedParentheses) {
  EXPECT_EQ(Error("(q1 + 1").message(), "unbalanced parentheses: \"(\" at offset 0 is not closed");
  EXPECT_ERROR(Error("2*((q1)"), kInvalidArgument, "\"(\" at offset 2 is not closed");
  EXPECT_EQ(Error("q1 + 1)").message(), "unbalanced parentheses: \")\" at offset 6 has no matching \"(\"");
  EXPECT_ERROR(Error("(q1))"), kInvalidArgument, "\")\" at offset 4 has no matching \"(\"");
}

TEST(ParseExpressionTest, DivisionOnlyByNonZeroConstants) {
  EXPECT_ERROR(Error("1/q1"), kInvalidArgument, "division by the non-constant \"q1\" at offset 2");
  EXPECT_ERROR(Error("q1^2/q1"), kInvalidArgument, "division by the non-constant \"q1\" at offset 5");
  EXPECT_ERROR(Error("3/(q2 + 1)"), kInvalidArgument, "division by the non-constant \"(q2 + 1)\" at offset 2");
  // Division by the zero polynomial, however it is written.
  EXPECT_EQ(Error("1/(q1-q1)").message(), "division by zero: the divisor \"(q1-q1)\" at offset 2 is zero");
  EXPECT_ERROR(Error("q1/0"), kInvalidArgument, "division by zero: the divisor \"0\" at offset 3");
  EXPECT_ERROR(Error("q1/(0.5 - 1/2)"), kInvalidArgument, "division by zero");
}

TEST(ParseExpressionTest, ExponentMustBeANonNegativeIntegerLiteral) {
  for (const auto& [text, found] : std::vector<std::pair<std::string, std::string>>{
           {"q1^-1", "\"-\""}, {"q1^1.5", "\"1.5\""}, {"q1^q2", "\"q2\""}, {"q1^(2)", "\"(\""},
           {"q1^2e1", "\"2e1\""}, {"q1^", "the end of the text"}}) {
    Status s = Error(text);
    EXPECT_EQ(s.code(), StatusCode::kInvalidArgument) << text;
    EXPECT_NE(s.message().find("the exponent after \"^\" at offset 3 must be a non-negative integer"), std::string::npos)
        << s.message();
    EXPECT_NE(s.message().find("found " + found), std::string::npos) << s.message();
  }
}

TEST(ParseExpressionTest, ImplicitMultiplicationIsRefused) {
  EXPECT_EQ(Error("2q1").message(),
            "missing operator before \"q1\" at offset 1: implicit multiplication is not allowed, write \"2*q1\"");
  EXPECT_ERROR(Error("2 q1"), kInvalidArgument, "missing operator before \"q1\" at offset 2");
  EXPECT_ERROR(Error("q1 q2"), kInvalidArgument, "missing operator before \"q2\" at offset 3");
  EXPECT_ERROR(Error("(q1)(q2)"), kInvalidArgument, "missing operator before \"(\" at offset 4");
  EXPECT_ERROR(Error("3(q1+1)"), kInvalidArgument, "missing operator before \"(\" at offset 1");
  EXPECT_ERROR(Error("(q1 2)"), kInvalidArgument, "missing operator before \"2\" at offset 4");
}

TEST(ParseExpressionTest, BadCharactersAndNumbers) {
  EXPECT_ERROR(Error("q1 # 2"), kInvalidArgument, "unexpected character \"#\" at offset 3");
  EXPECT_ERROR(Error("q1 \xC3\x97 2"), kInvalidArgument, "at offset 3");  // UTF-8 "×"
  EXPECT_ERROR(Error("q1 + 1.2.3"), kInvalidArgument, "\"1.2.3\" at offset 5 is not a number");
  EXPECT_ERROR(Error("."), kInvalidArgument, "\".\" at offset 0 is not a number");
  EXPECT_ERROR(Error("q1 + 1e401"), kLimitExceeded, "\"1e401\" at offset 5 has an exponent beyond the limit");
}

TEST(ParseExpressionTest, NamesMustBeDistinctIdentifiers) {
  EXPECT_ERROR(Error("1", {"q1", "q1"}), kInvalidArgument, "\"q1\" is given twice");
  EXPECT_ERROR(Error("1", {"2x"}), kInvalidArgument, "variable name \"2x\"");
  EXPECT_ERROR(Error("1", {""}), kInvalidArgument, "variable name \"\"");
  EXPECT_ERROR(Error("1", {"a b"}), kInvalidArgument, "variable name \"a b\"");
}

// --- limits ---------------------------------------------------------------------------------------

TEST(ParseExpressionTest, ExcessivePower) {
  EXPECT_EQ(Error("q1^65").message(), "exponent \"65\" at offset 3 exceeds the limit of 64");
  EXPECT_ERROR(Error("q1^99999999999999999999999999"), kLimitExceeded, "exceeds the limit of 64");
  EXPECT_ERROR(Error("2^3^4"), kLimitExceeded, "exponent \"3^4\" at offset 2 is more than the limit of 64");
  ExpressionLimits tight;
  tight.max_power = 8;
  EXPECT_EQ(Parse("2^3", kQ, tight), C(8));
  EXPECT_ERROR(Error("2^3^2", kQ, tight), kLimitExceeded, "more than the limit of 8");  // 3^2 = 9
}

TEST(ParseExpressionTest, ExcessiveTermsFailFast) {
  const std::vector<std::string> five = {"q1", "q2", "q3", "q4", "q5"};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(Error("(q1+q2+q3+q4+q5)^64", five).message(),
            "the power \"(q1+q2+q3+q4+q5)^64\" at offset 16 would have up to 814385 terms, beyond the limit of 10000");
  EXPECT_ERROR(Error("(q1+q2+q3+q4+q5+1)^64^1*(q1+q2)", five), kLimitExceeded, "terms, beyond the limit of 10000");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 1.0);  // refused from the estimate, not computed

  ExpressionLimits tight;
  tight.max_terms = 8;
  EXPECT_ERROR(Error("(q1+q2+q3)*(q1+q2+q3)", kQ, tight), kLimitExceeded,
               "the product \"(q1+q2+q3)*(q1+q2+q3)\" at offset 10 would have up to 9 terms, beyond the limit of 8");
  tight.max_terms = 9;  // the bound (9 pairs) fits: computed, 6 terms
  EXPECT_EQ(Parse("(q1+q2+q3)*(q1+q2+q3)", kQ, tight).terms().size(), 6u);
  tight.max_terms = 2;
  EXPECT_ERROR(Error("q1 + q2 + q3", kQ, tight), kLimitExceeded, "the sum \"q1 + q2 + q3\" at offset 8 has 3 terms");
  // Every intermediate result counts, not only the final one.
  EXPECT_ERROR(Error("q1 + q2 + q3 - q3", kQ, tight), kLimitExceeded, "has 3 terms, beyond the limit of 2");
}

TEST(ParseExpressionTest, ExcessiveDegreeAndCoefficientSize) {
  EXPECT_ERROR(Error("((q1^64)^64)^64"), kLimitExceeded, "would have degree 4096, beyond the limit of 256");
  EXPECT_ERROR(Error("(q1^64)^5"), kLimitExceeded, "the power \"(q1^64)^5\" at offset 7 would have degree 320");
  EXPECT_EQ(Parse("(q1^64)^4"), MultiPolynomial::Monomial({256, 0, 0}, 1));
  EXPECT_ERROR(Error("(q1^64)^2*(q2^64)^2*q3"), kLimitExceeded, "would have degree 257, beyond the limit of 256");
  EXPECT_ERROR(Error("1e400^4"), kLimitExceeded, "the power \"1e400^4\" at offset 5 would have coefficients of up to");
  EXPECT_ERROR(Error("1e400^4"), kLimitExceeded, "bits, beyond the limit of 4096");
  ExpressionLimits tight;
  tight.max_coefficient_bits = 64;
  EXPECT_ERROR(Error("123456789012345678901234567890", kQ, tight), kLimitExceeded,
               "the number \"123456789012345678901234...\" at offset 0 takes 98 bits");
  EXPECT_EQ(Parse("1099511627776*q1", kQ, tight), Q(1) * Rational(Integer("1099511627776")));  // 2^40: 42 bits
  EXPECT_ERROR(Error("(1099511627776*q1)*1099511627776", kQ, tight), kLimitExceeded,
               "the product \"(1099511627776*q1)*10995...\" at offset 18 would have coefficients of up to 84 bits");
}

TEST(ParseExpressionTest, ExcessiveWorkAcrossTheWholeExpression) {
  // (q1+q2+q3)^3 costs 16 + 28 units (its two steps), a sum of 10 terms 10 more.
  ExpressionLimits tight;
  tight.max_work = 60;
  MultiPolynomial s = Q(1) + Q(2) + Q(3);
  EXPECT_EQ(Parse("(q1+q2+q3)^3", kQ, tight), s * s * s);
  EXPECT_ERROR(Error("(q1+q2+q3)^3 + (q1+q2+q3)^3", kQ, tight), kLimitExceeded,
               "the power \"(q1+q2+q3)^3\" at offset 25 is too costly to expand: it would exceed the work limit of 60");
  tight.max_work = 10;
  EXPECT_ERROR(Error("(q1+q2+q3)*(q1+q2)", kQ, tight), kLimitExceeded, "at offset 10 is too costly");
  // Hostile: many cheap-to-write expensive powers. Refused within the default budget, quickly.
  std::string hostile;
  while (hostile.size() < 9000) hostile += "(q1+q2+q3+q4+q5+1)^12 + ";
  hostile += "1";
  const std::vector<std::string> five = {"q1", "q2", "q3", "q4", "q5"};
  const auto start = std::chrono::steady_clock::now();
  EXPECT_ERROR(Error(hostile, five), kLimitExceeded, "would exceed the work limit of 1000000 units");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, 5.0);  // about 0.3 s in a Release build
}

TEST(ParseExpressionTest, WorkBudgetSharedAcrossCalls) {
  ExpressionLimits tight;
  tight.max_work = 60;
  std::uint64_t spent = 0;
  EXPECT_TRUE(ParseExpression("(q1+q2+q3)^3", kQ, tight, &spent).ok());
  EXPECT_EQ(spent, 46u);  // the power's 16 + 28 and the sum's 2 (q1+q2+q3: two one-term additions)
  StatusOr<MultiPolynomial> second = ParseExpression("(q1+q2+q3)^3", kQ, tight, &spent);
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.status().code(), StatusCode::kLimitExceeded);
  EXPECT_NE(second.status().message().find("(46 spent before this one)"), std::string::npos) << second.status().message();
  EXPECT_TRUE(ParseExpression("q1 + q2", kQ, tight, &spent).ok());  // a few cheap units still fit
}

// The expansion looks at the deadline before every sum and product and between the slices of a
// large product: a passed deadline stops the first operation, and (q1+…+q8+1)^10 — 43,758 terms
// with the limits raised, seconds of expansion and one large product per step — stops within the
// slack of a 50 ms one, or of a client leaving after 50 ms.
TEST(ParseExpressionTest, ExpansionKeepsTheDeadline) {
  EXPECT_ERROR(ParseExpression("(q1+q2)*q3", kQ, {}, nullptr, Deadline::In(std::chrono::milliseconds(0))).status(),
               kDeadlineExceeded, "expansion");
  ExpressionLimits generous;
  generous.max_terms = 1000000;
  generous.max_work = 1000000000;
  const std::vector<std::string> eight = {"q1", "q2", "q3", "q4", "q5", "q6", "q7", "q8"};
  const std::string big = "(q1+q2+q3+q4+q5+q6+q7+q8+1)^10";
  auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(ParseExpression(big, eight, generous, nullptr, Deadline::In(std::chrono::milliseconds(50))).status().code(),
            StatusCode::kDeadlineExceeded);
  EXPECT_LT(testing::MillisecondsSince(start), 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancelled->store(true);
  });
  start = std::chrono::steady_clock::now();
  const Status s = ParseExpression(big, eight, generous, nullptr,
                                   Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled))
                       .status();
  const double ms = testing::MillisecondsSince(start);
  client.join();
  EXPECT_ERROR(s, kDeadlineExceeded, "client went away");
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

TEST(ParseExpressionTest, ExcessiveDepth) {
  std::string deep = std::string(10000, '(') + "q1" + std::string(10000, ')');
  // With the default limits the length check fires first; with a longer length limit, the depth.
  EXPECT_ERROR(Error(deep), kLimitExceeded, "expression of 20002 characters exceeds the limit of 10000");
  ExpressionLimits long_text;
  long_text.max_length = 100000;
  EXPECT_EQ(Error(deep, kQ, long_text).message(),
            "nesting of parentheses and signs deeper than 64 levels at offset 64");
  EXPECT_ERROR(Error(std::string(9000, '-') + "q1"), kLimitExceeded, "deeper than 64 levels at offset 64");
  // 64 levels are accepted.
  EXPECT_EQ(Parse(std::string(64, '(') + "q1" + std::string(64, ')')), Q(1));
  EXPECT_EQ(Parse(std::string(32, '-') + std::string(32, '(') + "q1" + std::string(32, ')')), Q(1));
  EXPECT_ERROR(Error(std::string(65, '(') + "q1" + std::string(65, ')')), kLimitExceeded, "at offset 64");
}

TEST(ParseExpressionTest, OverlongText) {
  std::string text = "q1";
  while (text.size() < 10000) text += "+1";  // exactly 10,000 characters
  ASSERT_EQ(text.size(), 10000u);
  EXPECT_EQ(Parse(text), Q(1) + C(4999));
  EXPECT_EQ(Error(text + " ").message(), "expression of 10001 characters exceeds the limit of 10000");
  EXPECT_EQ(Error(text + " ").code(), StatusCode::kLimitExceeded);
  ExpressionLimits tight;
  tight.max_length = 4;
  EXPECT_EQ(Parse("q1+1", kQ, tight), Q(1) + C(1));
  EXPECT_ERROR(Error("q1+11", kQ, tight), kLimitExceeded, "exceeds the limit of 4");
}

}  // namespace
}  // namespace dob
