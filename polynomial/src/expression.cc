#include "polynomial/expression.h"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cstdio>
#include <unordered_map>
#include <utility>

namespace dob {
namespace {

// ---------------------------------------------------------------------------------------------
// Saturating counts for the upper bounds (an estimate never wraps around).

constexpr std::uint64_t kCap = std::uint64_t{1} << 62;

std::uint64_t SatAdd(std::uint64_t a, std::uint64_t b) { return a >= kCap - std::min(b, kCap) ? kCap : a + b; }
std::uint64_t SatMul(std::uint64_t a, std::uint64_t b) {
  if (a == 0 || b == 0) return 0;
  return a > kCap / b ? kCap : a * b;
}

// C(n, k), saturated at kCap. Each partial product c·(n-k+i)/i is the integer C(n-k+i, i), and
// these grow with i, so stopping once one passes the cap is exact.
__extension__ typedef unsigned __int128 Wide;  // GCC/Clang; only for the binomial below

std::uint64_t Binomial(std::uint64_t n, std::uint64_t k) {
  if (k > n) return 0;
  k = std::min(k, n - k);
  Wide c = 1;
  for (std::uint64_t i = 1; i <= k; ++i) {
    c = c * (n - k + i) / i;
    if (c > kCap) return kCap;
  }
  return static_cast<std::uint64_t>(c);
}

std::uint64_t CeilLog2(std::uint64_t m) {
  std::uint64_t bits = 0;
  while ((std::uint64_t{1} << bits) < m && bits < 63) ++bits;
  return bits;
}

std::uint64_t Limbs(std::uint64_t bits) { return std::max<std::uint64_t>(1, (bits + 63) / 64); }

std::uint64_t BitsOf(const Integer& z) { return mpz_sizeinbase(z.get_mpz_t(), 2); }

// Size of a canonical rational as the limits count it: bits of numerator plus denominator.
std::uint64_t SizeOf(const Rational& q) { return BitsOf(q.get_num()) + BitsOf(q.get_den()); }

// ---------------------------------------------------------------------------------------------
// What the bounds need to know about an operand. With L the lcm of the denominators, every
// coefficient is n_i/L with integer n_i of at most `scaled_bits` bits; then each coefficient of
// a product A·B is a sum of at most min(|A|,|B|) terms n_i·m_j over L_A·L_B.

struct Shape {
  std::uint64_t terms = 0;
  std::uint64_t total_degree = 0;  // largest sum of exponents
  std::vector<int> min_e, max_e;   // per variable, over the terms
  std::uint64_t lcm_bits = 0;      // bits of L (capped: beyond the cap the exact value is moot)
  std::uint64_t scaled_bits = 0;   // bound on the bits of every n_i
  std::uint64_t max_size = 0;      // largest SizeOf of a coefficient, exactly
};

// Cost O(terms · (variables + one divisibility test)); `lcm_cap` stops the lcm from growing
// past what any product could accept.
Shape ShapeOf(const MultiPolynomial& p, std::uint64_t lcm_cap) {
  Shape s;
  const auto n = static_cast<std::size_t>(p.num_variables());
  s.terms = p.terms().size();
  s.min_e.assign(n, INT_MAX);
  s.max_e.assign(n, 0);
  Integer lcm = 1;
  bool capped = false;
  long long max_excess = LLONG_MIN;  // max over terms of bits(num) - bits(den)
  for (const auto& [e, c] : p.terms()) {
    std::uint64_t degree = 0;
    for (std::size_t i = 0; i < n; ++i) {
      degree += static_cast<std::uint64_t>(e[i]);
      s.min_e[i] = std::min(s.min_e[i], e[i]);
      s.max_e[i] = std::max(s.max_e[i], e[i]);
    }
    s.total_degree = std::max(s.total_degree, degree);
    const std::uint64_t num_bits = BitsOf(c.get_num()), den_bits = BitsOf(c.get_den());
    s.max_size = std::max(s.max_size, num_bits + den_bits);
    max_excess = std::max(max_excess, static_cast<long long>(num_bits) - static_cast<long long>(den_bits));
    if (!capped && mpz_divisible_p(lcm.get_mpz_t(), c.get_den_mpz_t()) == 0) {
      mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
      capped = BitsOf(lcm) > lcm_cap;
    }
  }
  if (s.terms == 0) return s;
  s.lcm_bits = capped ? lcm_cap + 1 : BitsOf(lcm);
  // bits(num · L/den) <= bits(num) + bits(L) - bits(den) + 1.
  const long long scaled = max_excess + static_cast<long long>(s.lcm_bits) + 1;
  s.scaled_bits = static_cast<std::uint64_t>(std::max(1LL, scaled));
  return s;
}

// Upper bound on the terms of A·B: pairs, the box of exponent ranges, and the number of
// monomials of degree <= deg A + deg B in the variables that occur.
std::uint64_t ProductTermBound(const Shape& a, const Shape& b) {
  std::uint64_t box = 1, used = 0;
  for (std::size_t i = 0; i < a.min_e.size(); ++i) {
    const auto width = static_cast<std::uint64_t>(a.max_e[i] - a.min_e[i]) + static_cast<std::uint64_t>(b.max_e[i] - b.min_e[i]);
    box = SatMul(box, width + 1);
    if (a.max_e[i] + b.max_e[i] > 0) ++used;
  }
  const std::uint64_t simplex = Binomial(used + a.total_degree + b.total_degree, used);
  return std::min({SatMul(a.terms, b.terms), box, simplex});
}

// Upper bound on the terms of P^k (k >= 1): multisets of k terms, the box, the monomials of
// degree <= k·deg P.
std::uint64_t PowerTermBound(const Shape& p, std::uint64_t k) {
  std::uint64_t box = 1, used = 0;
  for (std::size_t i = 0; i < p.min_e.size(); ++i) {
    box = SatMul(box, SatAdd(SatMul(k, static_cast<std::uint64_t>(p.max_e[i] - p.min_e[i])), 1));
    if (p.max_e[i] > 0) ++used;
  }
  const std::uint64_t simplex = Binomial(SatAdd(used, SatMul(k, p.total_degree)), used);
  const std::uint64_t multisets = Binomial(SatAdd(p.terms, k - 1), k);
  return std::min({multisets, box, simplex});
}

// Upper bound on the coefficient size (numerator + denominator bits) of A·B and of P^k.
std::uint64_t ProductBitsBound(const Shape& a, const Shape& b) {
  // Scaling by a single term: every coefficient is one product.
  if (a.terms == 1 || b.terms == 1) return SatAdd(a.max_size, b.max_size);
  return SatAdd(SatAdd(a.scaled_bits, b.scaled_bits), SatAdd(CeilLog2(std::min(a.terms, b.terms)), SatAdd(a.lcm_bits, b.lcm_bits)));
}
std::uint64_t PowerBitsBound(const Shape& p, std::uint64_t k) {
  if (p.terms == 1) return SatMul(k, p.max_size);  // bits(x^k) <= k·bits(x)
  return SatMul(k, SatAdd(SatAdd(p.scaled_bits, CeilLog2(p.terms)), p.lcm_bits));
}

// Work of one product, in the units of ExpressionLimits::max_work: (m·n + m + n)·(1 + a·b/32).
// Measured: a pair of word-sized coefficients costs ~0.1-0.25 µs (exponent-vector map insert
// dominates), and each further word-by-word product ~5 ns, i.e. 1/32 of that.
std::uint64_t ProductWork(std::uint64_t terms_a, std::uint64_t size_a, std::uint64_t terms_b, std::uint64_t size_b) {
  const std::uint64_t pairs = SatAdd(SatMul(terms_a, terms_b), SatAdd(terms_a, terms_b));
  const std::uint64_t per_pair_32ths = SatAdd(32, SatMul(Limbs(size_a), Limbs(size_b)));
  return SatMul(pairs, per_pair_32ths) >= kCap ? kCap : (SatMul(pairs, per_pair_32ths) + 31) / 32;
}

// ---------------------------------------------------------------------------------------------

// `text` quoted for a message: at most 24 characters, quotes and unprintable bytes escaped.
std::string Quote(std::string_view text) {
  constexpr std::size_t kShown = 24;
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (std::isprint(c)) {
      out += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02X", c);
      out += hex;
    }
  }
  if (text.size() > kShown) out += "...";
  return out + "\"";
}

std::string AtOffset(std::size_t offset) { return " at offset " + std::to_string(offset); }

bool IsNameStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool IsNameChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }
bool IsDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

enum class Tok { kEnd, kNumber, kName, kPlus, kMinus, kStar, kSlash, kCaret, kLParen, kRParen };

struct Token {
  Tok kind = Tok::kEnd;
  std::size_t begin = 0, end = 0;
};

// A parsed (sub)expression, expanded, with the span of text it came from.
struct Value {
  MultiPolynomial p;
  std::size_t begin = 0, end = 0;
};

class Parser {
 public:
  Parser(std::string_view text, const std::vector<std::string>& names, const ExpressionLimits& limits,
         std::uint64_t work_spent, const Deadline& deadline)
      : text_(text), names_(names), limits_(limits), deadline_(deadline), n_(static_cast<int>(names.size())),
        work_before_(work_spent), work_(work_spent) {}

  std::uint64_t work_spent() const { return work_; }

  StatusOr<MultiPolynomial> Run() {
    if (text_.size() > limits_.max_length) {
      return LimitExceeded("expression of " + std::to_string(text_.size()) +
                           " characters exceeds the limit of " + std::to_string(limits_.max_length));
    }
    for (std::size_t i = 0; i < names_.size(); ++i) {
      const std::string& name = names_[i];
      if (name.empty() || !IsNameStart(name[0]) || !std::all_of(name.begin(), name.end(), IsNameChar)) {
        return InvalidArgument("variable name " + Quote(name) + " (number " + std::to_string(i) +
                               ") is not a name: expected letters, digits and _, not starting with a digit");
      }
      if (!index_.emplace(std::string_view(name), static_cast<int>(i)).second) {
        return InvalidArgument("variable name " + Quote(name) + " is given twice");
      }
    }
    DOB_RETURN_IF_ERROR(Advance());
    if (cur_.kind == Tok::kEnd) {
      return InvalidArgument("empty expression" + AtOffset(cur_.begin) + ": expected a polynomial such as \"3 + q1\"");
    }
    DOB_ASSIGN_OR_RETURN(Value v, ParseSum());
    if (cur_.kind != Tok::kEnd) return Unexpected();
    if (v.p.terms().size() > limits_.max_terms) {  // only reachable for a single-term result
      return LimitExceeded("the expression has " + std::to_string(v.p.terms().size()) +
                           " terms, beyond the limit of " + std::to_string(limits_.max_terms));
    }
    return std::move(v.p);
  }

 private:
  std::string_view Text(std::size_t begin, std::size_t end) const { return text_.substr(begin, end - begin); }
  std::string Shown(const Token& t) const {
    return t.kind == Tok::kEnd ? std::string("the end of the text") : Quote(Text(t.begin, t.end));
  }

  // Lexes the next token into cur_ (the previous one moves to prev_).
  Status Advance() {
    prev_ = cur_;
    std::size_t i = cur_.end;
    while (i < text_.size() && std::isspace(static_cast<unsigned char>(text_[i]))) ++i;
    cur_ = Token{Tok::kEnd, i, i};
    if (i == text_.size()) return Status::Ok();
    const char c = text_[i];
    std::size_t j = i + 1;
    if (IsDigit(c) || c == '.') {
      j = i;
      while (j < text_.size() && IsDigit(text_[j])) ++j;
      if (j < text_.size() && text_[j] == '.') {
        ++j;
        while (j < text_.size() && IsDigit(text_[j])) ++j;
      }
      if (j < text_.size() && (text_[j] == 'e' || text_[j] == 'E')) {
        std::size_t k = j + 1;
        if (k < text_.size() && (text_[k] == '+' || text_[k] == '-')) ++k;
        if (k < text_.size() && IsDigit(text_[k])) {
          j = k;
          while (j < text_.size() && IsDigit(text_[j])) ++j;
        }
      }
      // "1.2.3", "1e5.2": keep the whole malformed literal together so ParseRational names it.
      if (j < text_.size() && text_[j] == '.') {
        while (j < text_.size() && (IsDigit(text_[j]) || text_[j] == '.')) ++j;
      }
      cur_ = Token{Tok::kNumber, i, j};
      return Status::Ok();
    }
    if (IsNameStart(c)) {
      while (j < text_.size() && IsNameChar(text_[j])) ++j;
      cur_ = Token{Tok::kName, i, j};
      return Status::Ok();
    }
    Tok kind;
    switch (c) {
      case '+': kind = Tok::kPlus; break;
      case '-': kind = Tok::kMinus; break;
      case '*': kind = Tok::kStar; break;
      case '/': kind = Tok::kSlash; break;
      case '^': kind = Tok::kCaret; break;
      case '(': kind = Tok::kLParen; break;
      case ')': kind = Tok::kRParen; break;
      default:
        if (std::isprint(static_cast<unsigned char>(c))) {
          return InvalidArgument("unexpected character " + Quote(text_.substr(i, 1)) + AtOffset(i) +
                                 ": expected a number, a name, an operator + - * / ^ or a parenthesis");
        }
        return InvalidArgument("unexpected byte " + Quote(text_.substr(i, 1)) + AtOffset(i) +
                               ": expressions are plain ASCII");
    }
    cur_ = Token{kind, i, j};
    return Status::Ok();
  }

  bool Is(Tok kind) const { return cur_.kind == kind; }
  bool StartsOperand() const { return Is(Tok::kNumber) || Is(Tok::kName) || Is(Tok::kLParen); }

  // cur_ ends a complete operand where neither an operator nor the expected end follows.
  Status Unexpected() const {
    if (StartsOperand()) {
      const std::string hint = std::string(Text(prev_.begin, prev_.end)) + "*" + std::string(Text(cur_.begin, cur_.end));
      return InvalidArgument("missing operator before " + Shown(cur_) + AtOffset(cur_.begin) +
                             ": implicit multiplication is not allowed, write " + Quote(hint));
    }
    if (Is(Tok::kRParen)) {
      return InvalidArgument("unbalanced parentheses: \")\"" + AtOffset(cur_.begin) + " has no matching \"(\"");
    }
    return InvalidArgument("unexpected " + Shown(cur_) + AtOffset(cur_.begin));
  }

  Status ExpectedOperand() const {
    // prev_ is the empty start token before the first token was read.
    const std::string where = prev_.kind == Tok::kEnd ? std::string() : " after " + Shown(prev_);
    return InvalidArgument("expected an operand" + where + AtOffset(cur_.begin) + ", found " + Shown(cur_));
  }

  Status Enter() {
    if (++depth_ > limits_.max_depth) {
      return LimitExceeded("nesting of parentheses and signs deeper than " + std::to_string(limits_.max_depth) +
                           " levels" + AtOffset(cur_.begin));
    }
    return Status::Ok();
  }
  void Leave() { --depth_; }

  Status Charge(std::uint64_t work, std::size_t offset, const std::string& what) {
    DOB_RETURN_IF_ERROR(deadline_.Check(kStage));  // before every product and sum
    if (work > limits_.max_work || work_ + work > limits_.max_work) {
      return LimitExceeded(what + AtOffset(offset) + " is too costly to expand: it would exceed the work limit of " +
                           std::to_string(limits_.max_work) + " units" +
                           (work_before_ > 0 ? " shared with earlier expressions (" + std::to_string(work_before_) +
                                                   " spent before this one)"
                                             : std::string()));
    }
    work_ += work;
    return Status::Ok();
  }

  // Checks the bounds of a product or power against the limits.
  Status CheckBounds(std::uint64_t terms, std::uint64_t degree, std::uint64_t bits, std::size_t offset,
                     const std::string& what) const {
    if (degree > static_cast<std::uint64_t>(std::max(limits_.max_degree, 0))) {
      return LimitExceeded(what + AtOffset(offset) + " would have degree " + std::to_string(degree) +
                           ", beyond the limit of " + std::to_string(limits_.max_degree));
    }
    if (terms > limits_.max_terms) {
      return LimitExceeded(what + AtOffset(offset) + " would have up to " +
                           (terms >= kCap ? std::string("2^62") : std::to_string(terms)) +
                           " terms, beyond the limit of " + std::to_string(limits_.max_terms));
    }
    if (bits > limits_.max_coefficient_bits) {
      return LimitExceeded(what + AtOffset(offset) + " would have coefficients of up to " +
                           (bits >= kCap ? std::string("2^62") : std::to_string(bits)) +
                           " bits, beyond the limit of " + std::to_string(limits_.max_coefficient_bits));
    }
    return Status::Ok();
  }

  StatusOr<MultiPolynomial> Multiply(const MultiPolynomial& a, const MultiPolynomial& b, std::size_t offset,
                                     const std::string& what) {
    if (a.is_zero() || b.is_zero()) return MultiPolynomial(n_);
    const Shape sa = ShapeOf(a, limits_.max_coefficient_bits), sb = ShapeOf(b, limits_.max_coefficient_bits);
    DOB_RETURN_IF_ERROR(CheckBounds(ProductTermBound(sa, sb), sa.total_degree + sb.total_degree,
                                    ProductBitsBound(sa, sb), offset, what));
    const std::uint64_t work = ProductWork(sa.terms, sa.max_size, sb.terms, sb.max_size);
    DOB_RETURN_IF_ERROR(Charge(work, offset, what));
    const MultiPolynomial& many = a.terms().size() >= b.terms().size() ? a : b;
    const MultiPolynomial& other = &many == &a ? b : a;
    if (work <= kSliceWork || many.terms().size() < 2) return a * b;
    // One product may be most of max_work (a good part of a second): the larger factor is
    // multiplied in slices of its terms, each about kSliceWork, the deadline looked at between them.
    const std::uint64_t slices = std::min<std::uint64_t>(many.terms().size(), (work + kSliceWork - 1) / kSliceWork);
    const std::size_t per_slice = static_cast<std::size_t>((many.terms().size() + slices - 1) / slices);
    MultiPolynomial out(n_), slice(n_);
    std::size_t taken = 0;
    for (const auto& [e, c] : many.terms()) {
      slice.AddTerm(e, c);
      if (++taken % per_slice != 0 && taken != many.terms().size()) continue;
      out += slice * other;
      slice = MultiPolynomial(n_);
      DOB_RETURN_IF_ERROR(deadline_.Check(kStage));
    }
    return out;
  }

  // base^k by repeated multiplication with the base (cheaper than squaring for sparse
  // polynomials), after checking the bounds of base^k and of the whole sequence's work.
  StatusOr<MultiPolynomial> Power(MultiPolynomial base, std::uint64_t k, std::size_t offset, const std::string& what) {
    if (k == 0) return MultiPolynomial::Constant(n_, 1);
    if (k == 1 || base.is_zero()) return base;
    const Shape s = ShapeOf(base, limits_.max_coefficient_bits);
    DOB_RETURN_IF_ERROR(CheckBounds(PowerTermBound(s, k), SatMul(k, s.total_degree), PowerBitsBound(s, k), offset, what));
    std::uint64_t work = 0;
    for (std::uint64_t j = 1; j < k; ++j) {  // the step base^j · base
      const std::uint64_t terms_j = j == 1 ? s.terms : std::min<std::uint64_t>(PowerTermBound(s, j), limits_.max_terms);
      const std::uint64_t bits_j = j == 1 ? s.max_size : std::min<std::uint64_t>(PowerBitsBound(s, j), limits_.max_coefficient_bits);
      work = SatAdd(work, ProductWork(terms_j, bits_j, s.terms, s.max_size));
    }
    if (work > limits_.max_work || work_ + work > limits_.max_work) return Charge(work, offset, what);
    MultiPolynomial result = base;
    for (std::uint64_t j = 1; j < k; ++j) {
      DOB_ASSIGN_OR_RETURN(result, Multiply(result, base, offset, what));
    }
    return result;
  }

  std::string Span(std::size_t begin, std::size_t end) const { return Quote(Text(begin, end)); }

  // expression := term (("+" | "-") term)*
  StatusOr<Value> ParseSum() {
    DOB_ASSIGN_OR_RETURN(Value v, ParseProduct());
    while (Is(Tok::kPlus) || Is(Tok::kMinus)) {
      const Token op = cur_;
      DOB_RETURN_IF_ERROR(Advance());
      DOB_ASSIGN_OR_RETURN(Value rhs, ParseProduct());
      DOB_RETURN_IF_ERROR(Charge(rhs.p.terms().size(), op.begin, "the sum"));
      if (op.kind == Tok::kPlus) {
        v.p += rhs.p;
      } else {
        v.p -= rhs.p;
      }
      v.end = rhs.end;
      if (v.p.terms().size() > limits_.max_terms) {
        return LimitExceeded("the sum " + Span(v.begin, v.end) + AtOffset(op.begin) + " has " +
                             std::to_string(v.p.terms().size()) + " terms, beyond the limit of " +
                             std::to_string(limits_.max_terms));
      }
      // Only the coefficients that rhs touched can have grown.
      for (const auto& [e, c] : rhs.p.terms()) {
        auto it = v.p.terms().find(e);
        if (it != v.p.terms().end() && SizeOf(it->second) > limits_.max_coefficient_bits) {
          return LimitExceeded("the sum " + Span(v.begin, v.end) + AtOffset(op.begin) + " has a coefficient of " +
                               std::to_string(SizeOf(it->second)) + " bits, beyond the limit of " +
                               std::to_string(limits_.max_coefficient_bits));
        }
      }
    }
    return v;
  }

  // term := signed (("*" | "/") signed)*
  StatusOr<Value> ParseProduct() {
    DOB_ASSIGN_OR_RETURN(Value v, ParseSigned());
    while (Is(Tok::kStar) || Is(Tok::kSlash)) {
      const Token op = cur_;
      DOB_RETURN_IF_ERROR(Advance());
      DOB_ASSIGN_OR_RETURN(Value rhs, ParseSigned());
      const std::string what = "the product " + Span(v.begin, rhs.end);
      if (op.kind == Tok::kStar) {
        DOB_ASSIGN_OR_RETURN(v.p, Multiply(v.p, rhs.p, op.begin, what));
      } else {
        if (rhs.p.is_zero()) {
          return InvalidArgument("division by zero: the divisor " + Span(rhs.begin, rhs.end) + AtOffset(rhs.begin) +
                                 " is zero");
        }
        const auto& terms = rhs.p.terms();
        const bool constant = terms.size() == 1 &&
            std::all_of(terms.begin()->first.begin(), terms.begin()->first.end(), [](int x) { return x == 0; });
        if (!constant) {
          return InvalidArgument("division by the non-constant " + Span(rhs.begin, rhs.end) + AtOffset(rhs.begin) +
                                 ": only division by a non-zero number keeps the result a polynomial");
        }
        const Rational inverse = 1 / terms.begin()->second;
        DOB_ASSIGN_OR_RETURN(v.p, Multiply(v.p, MultiPolynomial::Constant(n_, inverse), op.begin,
                                           "the quotient " + Span(v.begin, rhs.end)));
      }
      v.end = rhs.end;
    }
    return v;
  }

  // signed := ("+" | "-") signed | power
  StatusOr<Value> ParseSigned() {
    if (!Is(Tok::kPlus) && !Is(Tok::kMinus)) return ParsePower();
    const Token sign = cur_;
    DOB_RETURN_IF_ERROR(Enter());
    DOB_RETURN_IF_ERROR(Advance());
    DOB_ASSIGN_OR_RETURN(Value v, ParseSigned());
    if (sign.kind == Tok::kMinus) v.p *= Rational(-1);
    v.begin = sign.begin;
    Leave();
    return v;
  }

  // power := factor ("^" exponent)?,  exponent := digits ("^" exponent)?
  StatusOr<Value> ParsePower() {
    DOB_ASSIGN_OR_RETURN(Value base, ParsePrimary());
    if (!Is(Tok::kCaret)) return base;
    const Token caret = cur_;
    const auto max_power = static_cast<std::uint64_t>(std::max(limits_.max_power, 0));
    std::vector<std::uint64_t> tower;
    std::size_t tower_begin = 0;
    do {
      DOB_RETURN_IF_ERROR(Advance());
      const std::string_view literal = Text(cur_.begin, cur_.end);
      if (!Is(Tok::kNumber) || !std::all_of(literal.begin(), literal.end(), IsDigit)) {
        return InvalidArgument("the exponent after " + Shown(prev_) + AtOffset(cur_.begin) +
                               " must be a non-negative integer written with digits only, such as 2; found " +
                               Shown(cur_));
      }
      std::uint64_t value = 0;
      for (char d : literal) {
        value = value * 10 + static_cast<std::uint64_t>(d - '0');
        if (value > max_power) {
          return LimitExceeded("exponent " + Quote(literal) + AtOffset(cur_.begin) + " exceeds the limit of " +
                               std::to_string(limits_.max_power));
        }
      }
      if (tower.empty()) tower_begin = cur_.begin;
      tower.push_back(value);
      DOB_RETURN_IF_ERROR(Advance());
    } while (Is(Tok::kCaret));
    // Right-associative: a^b^c = a^(b^c); every partial value must stay within max_power.
    std::uint64_t k = tower.back();
    for (std::size_t i = tower.size() - 1; i-- > 0;) {
      const std::uint64_t b = tower[i];
      std::uint64_t r = 1;
      if (b == 0) {
        r = k == 0 ? 1 : 0;
      } else if (b > 1) {
        for (std::uint64_t step = 0; step < k && r <= max_power; ++step) r *= b;
      }
      if (r > max_power) {
        return LimitExceeded("exponent " + Span(tower_begin, prev_.end) + AtOffset(tower_begin) +
                             " is more than the limit of " + std::to_string(limits_.max_power));
      }
      k = r;
    }
    const std::string what = "the power " + Span(base.begin, prev_.end);
    DOB_ASSIGN_OR_RETURN(base.p, Power(std::move(base.p), k, caret.begin, what));
    base.end = prev_.end;
    return base;
  }

  // factor := number | name | "(" expression ")"
  StatusOr<Value> ParsePrimary() {
    const Token t = cur_;
    switch (t.kind) {
      case Tok::kNumber: {
        StatusOr<Rational> q = ParseRational(Text(t.begin, t.end), limits_.number);
        if (!q.ok()) {
          // ParseRational's messages open with the quoted text: put the offset right after it.
          const std::string quoted = Quote(Text(t.begin, t.end));
          std::string message = q.status().message();
          if (message.rfind(quoted, 0) == 0) {
            message.insert(quoted.size(), AtOffset(t.begin));
          } else {
            message = "the number " + quoted + AtOffset(t.begin) + ": " + message;
          }
          return Status(q.status().code(), message);
        }
        if (SizeOf(*q) > limits_.max_coefficient_bits) {
          return LimitExceeded("the number " + Shown(t) + AtOffset(t.begin) + " takes " + std::to_string(SizeOf(*q)) +
                               " bits, beyond the limit of " + std::to_string(limits_.max_coefficient_bits));
        }
        DOB_RETURN_IF_ERROR(Advance());
        return Value{MultiPolynomial::Constant(n_, *q), t.begin, t.end};
      }
      case Tok::kName: {
        auto it = index_.find(Text(t.begin, t.end));
        if (it == index_.end()) return UnknownName(t);
        DOB_RETURN_IF_ERROR(Advance());
        return Value{MultiPolynomial::Variable(n_, it->second), t.begin, t.end};
      }
      case Tok::kLParen: {
        DOB_RETURN_IF_ERROR(Enter());
        DOB_RETURN_IF_ERROR(Advance());
        DOB_ASSIGN_OR_RETURN(Value v, ParseSum());
        if (Is(Tok::kEnd)) {
          return InvalidArgument("unbalanced parentheses: \"(\"" + AtOffset(t.begin) + " is not closed");
        }
        if (!Is(Tok::kRParen)) return Unexpected();
        v.begin = t.begin;
        v.end = cur_.end;
        DOB_RETURN_IF_ERROR(Advance());
        Leave();
        return v;
      }
      default:
        return ExpectedOperand();
    }
  }

  Status UnknownName(const Token& t) const {
    std::string known;
    constexpr std::size_t kListed = 20;
    for (std::size_t i = 0; i < names_.size() && i < kListed; ++i) known += (i ? ", " : "") + names_[i];
    if (names_.size() > kListed) known += ", ... (" + std::to_string(names_.size()) + " in all)";
    return InvalidArgument("unknown name " + Shown(t) + AtOffset(t.begin) +
                           (names_.empty() ? std::string("; no variables are defined here") : "; known: " + known));
  }

  std::string_view text_;
  // Work units (ExpressionLimits::max_work) of one slice of a large product: a few milliseconds.
  static constexpr std::uint64_t kSliceWork = 20000;
  static constexpr const char* kStage = "the expansion of an expression";

  const std::vector<std::string>& names_;
  const ExpressionLimits& limits_;
  const Deadline& deadline_;
  const int n_;
  std::unordered_map<std::string_view, int> index_;
  Token cur_, prev_;
  int depth_ = 0;
  const std::uint64_t work_before_;
  std::uint64_t work_;
};

}  // namespace

StatusOr<MultiPolynomial> ParseExpression(std::string_view text, const std::vector<std::string>& names,
                                          const ExpressionLimits& limits, std::uint64_t* work_spent,
                                          const Deadline& deadline) {
  Parser parser(text, names, limits, work_spent != nullptr ? *work_spent : 0, deadline);
  StatusOr<MultiPolynomial> out = parser.Run();
  if (work_spent != nullptr) *work_spent = parser.work_spent();
  return out;
}

}  // namespace dob
