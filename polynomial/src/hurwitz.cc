#include "polynomial/hurwitz.h"

#include <algorithm>
#include <cassert>
#include <climits>
#include <cstdint>

namespace dob {
namespace {

// Fraction-free (Bareiss) determinant over Z: every division is exact, no gcds. Works in
// place on `m` (destroyed) with one temporary: the GMP calls reuse the entries' storage.
// `deadline` is looked at before every pivot step (one step of a 39×39 minor with
// thousand-digit entries takes milliseconds): false, `out` unset, once it has expired.
bool Determinant(std::vector<std::vector<Integer>>& m, Integer& out, const Deadline& deadline) {
  const std::size_t n = m.size();
  out = 1;
  if (n == 0) return true;
  Integer previous = 1, t;
  int sign = 1;
  for (std::size_t k = 0; k + 1 < n; ++k) {
    if (deadline.expired()) return false;
    if (m[k][k] == 0) {
      std::size_t swap = k + 1;
      while (swap < n && m[swap][k] == 0) ++swap;
      if (swap == n) {
        out = 0;
        return true;
      }
      std::swap(m[swap], m[k]);
      sign = -sign;
    }
    for (std::size_t i = k + 1; i < n; ++i) {
      for (std::size_t j = k + 1; j < n; ++j) {
        mpz_mul(t.get_mpz_t(), m[i][j].get_mpz_t(), m[k][k].get_mpz_t());
        mpz_submul(t.get_mpz_t(), m[i][k].get_mpz_t(), m[k][j].get_mpz_t());
        mpz_divexact(m[i][j].get_mpz_t(), t.get_mpz_t(), previous.get_mpz_t());
      }
    }
    previous = m[k][k];
  }
  out = sign * m[n - 1][n - 1];
  return true;
}

// Δ_{n−1} of a_0..a_n for n = 3, 4, 5 in closed form (the Hurwitz matrix is mostly zeros there):
//   n = 3: a2·a1 − a3·a0
//   n = 4: a3·(a2·a1 − a3·a0) − a4·a1²
//   n = 5: (a4·a3 − a5·a2)(a2·a1 − a3·a0) − (a4·a1 − a5·a0)²
// a handful of multiplications instead of an (n−1)×(n−1) elimination. For n = 5, `delta2`
// (optional) receives Δ_2 = a4·a3 − a5·a2 on the way.
void LastHurwitzMinor(const mpz_srcptr* a, int n, mpz_ptr out, mpz_ptr delta2 = nullptr) {
  assert(n >= 3 && n <= 5);
  Integer t1, t2, t3;
  mpz_mul(t2.get_mpz_t(), a[2], a[1]);  // a2·a1 − a3·a0
  mpz_submul(t2.get_mpz_t(), a[3], a[0]);
  if (n == 3) {
    mpz_swap(out, t2.get_mpz_t());
  } else if (n == 4) {
    mpz_mul(out, a[3], t2.get_mpz_t());
    mpz_mul(t1.get_mpz_t(), a[1], a[1]);
    mpz_submul(out, a[4], t1.get_mpz_t());
  } else {
    mpz_mul(t1.get_mpz_t(), a[4], a[3]);  // a4·a3 − a5·a2
    mpz_submul(t1.get_mpz_t(), a[5], a[2]);
    mpz_mul(t3.get_mpz_t(), a[4], a[1]);  // a4·a1 − a5·a0
    mpz_submul(t3.get_mpz_t(), a[5], a[0]);
    mpz_mul(out, t1.get_mpz_t(), t2.get_mpz_t());
    mpz_submul(out, t3.get_mpz_t(), t3.get_mpz_t());
    if (delta2 != nullptr) mpz_set(delta2, t1.get_mpz_t());
  }
}

// ScaledHurwitzDeterminantFromValues in machine words: node values below 2^63 (the interval
// families' usual ones) give Δ_{n−1} and its interpolation in 128-bit integers most of the
// time. Every operation is checked (GCC's __builtin_*_overflow), and the first overflow hands
// the whole computation back to GMP, so the result is exact either way.
__extension__ typedef __int128 Wide;  // __extension__: a GNU type, accepted under -Wpedantic
__extension__ typedef unsigned __int128 UnsignedWide;

bool Mul(Wide a, Wide b, Wide* out) { return !__builtin_mul_overflow(a, b, out); }
bool Sub(Wide a, Wide b, Wide* out) { return !__builtin_sub_overflow(a, b, out); }
bool Add(Wide a, Wide b, Wide* out) { return !__builtin_add_overflow(a, b, out); }

// LastHurwitzMinor's closed forms (`delta2`, optional, as there); false on overflow.
bool LastHurwitzMinorWide(const Wide* a, int n, Wide* out, Wide* delta2 = nullptr) {
  Wide p, q, t2;
  if (!Mul(a[2], a[1], &p) || !Mul(a[3], a[0], &q) || !Sub(p, q, &t2)) return false;
  if (n == 3) {
    *out = t2;
    return true;
  }
  if (n == 4) {
    Wide x, y, z;
    return Mul(a[3], t2, &x) && Mul(a[1], a[1], &y) && Mul(a[4], y, &z) && Sub(x, z, out);
  }
  Wide t1, t3, x, y;
  if (!(Mul(a[4], a[3], &p) && Mul(a[5], a[2], &q) && Sub(p, q, &t1) && Mul(a[4], a[1], &p) &&
        Mul(a[5], a[0], &q) && Sub(p, q, &t3) && Mul(t1, t2, &x) && Mul(t3, t3, &y) && Sub(x, y, out))) {
    return false;
  }
  if (delta2 != nullptr) *delta2 = t1;
  return true;
}

Integer FromWide(Wide v) {
  if (v >= LONG_MIN && v <= LONG_MAX) return Integer(static_cast<long>(v));
  const bool negative = v < 0;
  const UnsignedWide magnitude = negative ? -static_cast<UnsignedWide>(v) : static_cast<UnsignedWide>(v);
  const std::uint64_t words[2] = {static_cast<std::uint64_t>(magnitude), static_cast<std::uint64_t>(magnitude >> 64)};
  Integer out;
  mpz_import(out.get_mpz_t(), 2, -1, sizeof(std::uint64_t), 0, 0, words);
  if (negative) mpz_neg(out.get_mpz_t(), out.get_mpz_t());
  return out;
}

// a[0..n] as machine words, false when one does not fit a long.
bool ToWords(const mpz_srcptr* a, int n, Wide* words) {
  for (int i = 0; i <= n; ++i) {
    if (!mpz_fits_slong_p(a[i])) return false;
    words[i] = mpz_get_si(a[i]);
  }
  return true;
}

// The checked operations of Interpolate for GMP integers, which cannot overflow.
bool Sub(const Integer& a, const Integer& b, Integer* out) {
  mpz_sub(out->get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return true;
}
bool Add(const Integer& a, const Integer& b, Integer* out) {
  mpz_add(out->get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return true;
}
bool Mul(const Integer& a, long b, Integer* out) {
  mpz_mul_si(out->get_mpz_t(), a.get_mpz_t(), b);
  return true;
}
bool Mul(const Integer& a, const Integer& b, Integer* out) {
  mpz_mul(out->get_mpz_t(), a.get_mpz_t(), b.get_mpz_t());
  return true;
}

// The polynomial f of degree ≤ N from its values f[x] at x = 0..N, times N!, ascending, in
// integers throughout, into `u`; f is overwritten. In T = Integer or Wide (false when a Wide
// operation overflows, or when `deadline` has expired: it is looked at once per pass, O(N)
// operations, since the whole is O(N²) on numbers of thousands of digits for N in the
// thousands).
template <class T>
bool Interpolate(std::vector<T>& f, int last, std::vector<T>& u, const Deadline& deadline) {
  // Forward differences: f[i] becomes Δ^i f(0), integers, and f(x) = Σ Δ^i f(0)·C(x, i).
  for (int level = 1; level <= last; ++level) {
    if (deadline.expired()) return false;
    for (int i = last; i >= level; --i) {
      if (!Sub(f[static_cast<std::size_t>(i)], f[static_cast<std::size_t>(i - 1)], &f[static_cast<std::size_t>(i)])) return false;
    }
  }
  // N!·f(x) = U_0 with U_N = Δ^N f(0), U_i = Δ^i f(0)·N!/i! + (x − i)·U_{i+1}.
  u.assign(1, f[static_cast<std::size_t>(last)]);
  u.reserve(static_cast<std::size_t>(last) + 1);
  T ratio(1), t;  // ratio = N!/i!
  for (int i = last - 1; i >= 0; --i) {
    if (deadline.expired() || !Mul(ratio, i + 1, &ratio)) return false;
    // u ← (x − i)·u + f_i·N!/i!, in place from the top: u[c] ← u[c−1] − i·u[c].
    u.emplace_back(0);
    for (std::size_t c = u.size() - 1; c >= 1; --c) {
      if (!Mul(u[c], i, &t) || !Sub(u[c - 1], t, &u[c])) return false;
    }
    if (!Mul(u[0], -i, &u[0]) || !Mul(f[static_cast<std::size_t>(i)], ratio, &t) || !Add(u[0], t, &u[0])) return false;
  }
  while (u.size() > 1 && u.back() == 0) u.pop_back();
  return true;
}

}  // namespace

StatusOr<Integer> IntegerDeterminant(std::vector<std::vector<Integer>> matrix, const Deadline& deadline) {
  Integer out;
  if (!Determinant(matrix, out, deadline)) return deadline.Check("a determinant");
  return out;
}

std::vector<std::vector<Rational>> HurwitzMatrix(const std::vector<Rational>& a) {
  assert(a.size() >= 2);
  const int n = static_cast<int>(a.size()) - 1;
  std::vector<std::vector<Rational>> h(static_cast<std::size_t>(n), std::vector<Rational>(static_cast<std::size_t>(n)));
  for (int i = 1; i <= n; ++i) {
    for (int j = 1; j <= n; ++j) {
      int index = n - 2 * j + i;
      if (index >= 0 && index <= n) h[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)] = a[static_cast<std::size_t>(index)];
    }
  }
  return h;
}

Rational HurwitzDeterminant(const std::vector<Rational>& a, int k) {
  const int n = static_cast<int>(a.size()) - 1;
  assert(k >= 1 && k <= n);
  // Scale to integers: with L the lcm of the denominators, Δ_k(L·a) = L^k Δ_k(a).
  Integer lcm = 1;
  for (const auto& c : a) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
  std::vector<Integer> scaled;
  scaled.reserve(a.size());
  for (const auto& c : a) scaled.push_back(c.get_num() * (lcm / c.get_den()));
  std::vector<std::vector<Integer>> m(static_cast<std::size_t>(k), std::vector<Integer>(static_cast<std::size_t>(k)));
  for (int i = 1; i <= k; ++i) {
    for (int j = 1; j <= k; ++j) {
      int index = n - 2 * j + i;
      if (index >= 0 && index <= n) m[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)] = scaled[static_cast<std::size_t>(index)];
    }
  }
  Integer power;
  mpz_pow_ui(power.get_mpz_t(), lcm.get_mpz_t(), static_cast<unsigned long>(k));
  Integer minor;
  Determinant(m, minor, Deadline::Never());  // never expires
  Rational det(minor, power);
  det.canonicalize();
  return det;
}

StatusOr<std::vector<std::vector<Integer>>> ValuesAtNodes(const std::vector<std::vector<Integer>>& ascending, int k,
                                                          int d, const Deadline& deadline) {
  const int last = k * d;
  std::vector<std::vector<Integer>> out(ascending.size());
  for (std::size_t j = 0; j < ascending.size(); ++j) {
    DOB_RETURN_IF_ERROR(deadline.Check("the values of a Hurwitz determinant's coefficients"));
    out[j].resize(static_cast<std::size_t>(last) + 1);  // zeros, initialised in place (no copies)
    const std::vector<Integer>& c = ascending[j];
    if (c.empty()) continue;  // the zero polynomial: zeros
    // Coefficients below 2^63: Horner in checked 128-bit arithmetic (GMP for a value that does
    // not fit, below).
    const bool words = std::all_of(c.begin(), c.end(), [](const Integer& x) { return x.fits_slong_p(); });
    for (int x = 0; x <= last; ++x) {
      Integer& v = out[j][static_cast<std::size_t>(x)];  // Horner, in place, from the top
      if (x == 0) {
        v = c.front();
        continue;
      }
      if (words) {
        Wide w = c.back().get_si();
        bool ok = true;
        for (std::size_t i = c.size() - 1; ok && i-- > 0;) ok = Mul(w, x, &w) && Add(w, c[i].get_si(), &w);
        if (ok) {
          v = FromWide(w);
          continue;
        }
      }
      v = c.back();
      for (std::size_t i = c.size() - 1; i-- > 0;) {
        mpz_mul_si(v.get_mpz_t(), v.get_mpz_t(), x);
        mpz_add(v.get_mpz_t(), v.get_mpz_t(), c[i].get_mpz_t());
      }
    }
  }
  return out;
}

StatusOr<std::vector<Integer>> ScaledHurwitzDeterminant(const std::vector<std::vector<Integer>>& scaled, int k,
                                                        const Deadline& deadline) {
  assert(k >= 1 && k <= static_cast<int>(scaled.size()) - 1);
  int d = 0;
  for (const auto& c : scaled) d = std::max(d, static_cast<int>(c.size()) - 1);
  DOB_ASSIGN_OR_RETURN(const std::vector<std::vector<Integer>> values, ValuesAtNodes(scaled, k, d, deadline));
  std::vector<const std::vector<Integer>*> pointers;
  pointers.reserve(values.size());
  for (const auto& v : values) pointers.push_back(&v);
  return ScaledHurwitzDeterminantFromValues(pointers, k, d, deadline);
}

StatusOr<std::vector<Integer>> ScaledHurwitzDeterminantFromValues(const std::vector<const std::vector<Integer>*>& values,
                                                                  int k, int d, const Deadline& deadline) {
  constexpr const char* kStage = "a Hurwitz determinant";
  const int n = static_cast<int>(values.size()) - 1;
  assert(k >= 1 && k <= n);
  // Values f(x) = Δ_k(x) at x = 0, 1, ..., N with N = k·d (an integer polynomial of degree ≤ N).
  const int last = k * d;
  const bool closed_form = k == n - 1 && n >= 3 && n <= 5;  // LastHurwitzMinor
  const auto node = [&values, n](int x, mpz_srcptr* a) {
    for (int j = 0; j <= n; ++j) a[j] = (*values[static_cast<std::size_t>(j)])[static_cast<std::size_t>(x)].get_mpz_t();
  };
  if (closed_form) {
    // Machine words first: Δ_{n−1} at the nodes and the interpolation in checked 128-bit
    // arithmetic; a value beyond a long or any overflow leaves it to GMP below.
    std::vector<Wide> f(static_cast<std::size_t>(last) + 1), u;
    bool fits = true;
    for (int x = 0; x <= last && fits; ++x) {
      mpz_srcptr a[6];
      Wide w[6];
      node(x, a);
      fits = ToWords(a, n, w) && LastHurwitzMinorWide(w, n, &f[static_cast<std::size_t>(x)]);
    }
    // Small and fast (N ≤ 4·d): no deadline checks inside.
    if (fits && Interpolate(f, last, u, Deadline::Never())) {
      std::vector<Integer> out;
      out.reserve(u.size());
      for (Wide c : u) out.push_back(FromWide(c));
      return out;  // N!·Δ_k, ascending
    }
  }
  std::vector<Integer> f(static_cast<std::size_t>(last) + 1);
  std::vector<std::vector<Integer>> m;
  if (!closed_form) m.assign(static_cast<std::size_t>(k), std::vector<Integer>(static_cast<std::size_t>(k)));
  for (int x = 0; x <= last; ++x) {
    // One check per node: a node is one minor (up to 39×39 with entries of thousands of digits).
    DOB_RETURN_IF_ERROR(deadline.Check(kStage));
    if (closed_form) {
      mpz_srcptr a[6];
      node(x, a);
      LastHurwitzMinor(a, n, f[static_cast<std::size_t>(x)].get_mpz_t());
      continue;
    }
    for (int i = 1; i <= k; ++i) {
      for (int j = 1; j <= k; ++j) {
        const int index = n - 2 * j + i;
        Integer& entry = m[static_cast<std::size_t>(i - 1)][static_cast<std::size_t>(j - 1)];
        if (index >= 0 && index <= n) {
          entry = (*values[static_cast<std::size_t>(index)])[static_cast<std::size_t>(x)];
        } else {
          entry = 0;
        }
      }
    }
    if (!Determinant(m, f[static_cast<std::size_t>(x)], deadline)) return deadline.Check(kStage);
  }
  std::vector<Integer> u;
  // GMP cannot overflow: false means the deadline expired.
  if (!Interpolate(f, last, u, deadline)) return deadline.Check("the interpolation of a Hurwitz determinant");
  return u;  // N!·Δ_k, ascending
}

StatusOr<Polynomial> HurwitzDeterminant(const std::vector<Polynomial>& a, int k, const Deadline& deadline) {
  assert(k >= 1 && k < static_cast<int>(a.size()));
  int d = 0;
  for (const auto& c : a) d = std::max(d, c.degree());
  // All in integers (rational arithmetic spent most of its time in gcds): with L the lcm of every
  // denominator, Δ_k(L·a) = L^k·Δ_k(a), an integer polynomial in g0 of degree ≤ k·d.
  Integer lcm = 1;
  for (const auto& c : a) {
    for (const auto& x : c.coefficients()) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), x.get_den_mpz_t());
  }
  std::vector<std::vector<Integer>> scaled(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    for (const auto& x : a[j].coefficients()) scaled[j].push_back(x.get_num() * (lcm / x.get_den()));
    // A zero coefficient polynomial has no entries; the degree d below counts from the others.
  }
  // Pad every coefficient to degree d so that N = k·d matches the rational degree bound.
  for (auto& c : scaled) c.resize(static_cast<std::size_t>(d) + 1);
  DOB_ASSIGN_OR_RETURN(std::vector<Integer> u, ScaledHurwitzDeterminant(scaled, k, deadline));
  // Divide by N!·L^k to get Δ_k(a) itself.
  Integer scale, factorial = 1;
  mpz_pow_ui(scale.get_mpz_t(), lcm.get_mpz_t(), static_cast<unsigned long>(k));
  mpz_fac_ui(factorial.get_mpz_t(), static_cast<unsigned long>(k * d));
  scale *= factorial;
  std::vector<Rational> out;
  out.reserve(u.size());
  for (auto& c : u) {
    DOB_RETURN_IF_ERROR(deadline.Check("the reduction of a Hurwitz determinant"));  // a gcd each
    Rational r(c, scale);
    r.canonicalize();
    out.push_back(std::move(r));
  }
  return Polynomial(std::move(out));
}

bool IsHurwitz(const std::vector<Rational>& a) {
  // Scaling by the positive lcm of the denominators keeps the roots: the integer test decides.
  Integer lcm = 1;
  for (const auto& c : a) mpz_lcm(lcm.get_mpz_t(), lcm.get_mpz_t(), c.get_den_mpz_t());
  if (lcm == 1) {  // integers already: the numerators, by pointer
    std::vector<mpz_srcptr> numerators(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) numerators[i] = a[i].get_num_mpz_t();
    return IsHurwitz(numerators.data(), static_cast<int>(a.size()) - 1);
  }
  std::vector<Integer> b(a.size());
  for (std::size_t i = 0; i < a.size(); ++i) ScaleToInteger(b[i], a[i], lcm);
  return IsHurwitz(b);
}

bool IsHurwitz(const mpz_srcptr* a, int n) {
  if (n < 0 || mpz_sgn(a[n]) == 0) return false;
  if (n > 5) {
    std::vector<Integer> b(static_cast<std::size_t>(n) + 1);
    for (int i = 0; i <= n; ++i) mpz_set(b[static_cast<std::size_t>(i)].get_mpz_t(), a[i]);
    return IsHurwitz(std::move(b));
  }
  // Necessary condition first: every coefficient non-zero with the leading one's sign.
  const int sign = mpz_sgn(a[n]);
  for (int i = 0; i <= n; ++i) {
    if (mpz_sgn(a[i]) != sign) return false;
  }
  if (n <= 2) return true;  // positive coefficients suffice up to degree 2
  // Liénard–Chipart: with every coefficient positive, Hurwitz iff Δ_{n−1} > 0, Δ_{n−3} > 0, …
  // — for n = 3, 4 only Δ_{n−1} (Δ_1 = a_{n−1} > 0 already), for n = 5 also Δ_2. With every
  // coefficient negative the test is on −a, whose minors are Δ_k(−a) = (−1)^k·Δ_k(a).
  const int flip = sign < 0 && (n - 1) % 2 == 1 ? -1 : 1;
  // Coefficients below 2^63 (the gap tests' usual ones): the minors in checked 128-bit
  // arithmetic, GMP when a value does not fit or a product overflows.
  Wide w[6], wide = 0, wide2 = 0;
  if (ToWords(a, n, w) && LastHurwitzMinorWide(w, n, &wide, &wide2)) return flip * ((wide > 0) - (wide < 0)) > 0 && (n != 5 || wide2 > 0);
  Integer delta, delta2;
  LastHurwitzMinor(a, n, delta.get_mpz_t(), delta2.get_mpz_t());
  return flip * sgn(delta) > 0 && (n != 5 || sgn(delta2) > 0);
}

bool IsHurwitz(std::vector<Integer> b) {
  if (b.empty() || b.back() == 0) return false;
  const std::size_t n = b.size() - 1;
  if (n <= 5) {  // Liénard–Chipart (the pointer form)
    mpz_srcptr a[6];
    for (std::size_t j = 0; j <= n; ++j) a[j] = b[j].get_mpz_t();
    return IsHurwitz(a, static_cast<int>(n));
  }
  // Necessary condition first: every coefficient non-zero with the leading one's sign.
  const int sign = sgn(b.back());
  for (auto& c : b) {
    if (sgn(c) != sign) return false;
    if (sign < 0) c = -c;
  }
  // The Routh array in integers, fraction-free: row F_k = Δ_{k−1}·R_k of the rational array R
  // (Δ_0 = Δ_{−1} = 1), so that F_k[0] = Δ_k and
  // F_{k+1}[i] = (F_k[0]·F_{k−1}[i+1] − F_{k−1}[0]·F_k[i+1]) / Δ_{k−2}, an exact division (the
  // entries are minors of the Hurwitz matrix). Hurwitz iff every F_k[0] > 0.
  std::vector<Integer> upper, lower;
  upper.reserve(n / 2 + 1);
  lower.reserve(n / 2 + 1);
  for (std::size_t k = 0; k <= n; k += 2) upper.push_back(std::move(b[n - k]));
  for (std::size_t k = 1; k <= n; k += 2) lower.push_back(std::move(b[n - k]));
  std::vector<Integer> first = {upper[0], lower[0]};  // F_k[0]
  for (std::size_t row = 1; row < n; ++row) {
    if (lower.empty() || lower[0] <= 0) return false;
    const Integer* divisor = row >= 3 ? &first[row - 2] : nullptr;  // Δ_{row−2} (none: 1)
    std::vector<Integer> next;
    next.reserve(upper.size());
    for (std::size_t i = 0; i + 1 < upper.size(); ++i) {
      Integer v;
      mpz_mul(v.get_mpz_t(), lower[0].get_mpz_t(), upper[i + 1].get_mpz_t());
      if (i + 1 < lower.size()) mpz_submul(v.get_mpz_t(), upper[0].get_mpz_t(), lower[i + 1].get_mpz_t());
      if (divisor != nullptr && *divisor != 1) mpz_divexact(v.get_mpz_t(), v.get_mpz_t(), divisor->get_mpz_t());
      next.push_back(std::move(v));
    }
    upper = std::move(lower);
    lower = std::move(next);
    first.push_back(lower.empty() ? Integer(0) : lower[0]);
  }
  return !lower.empty() && lower[0] > 0;
}

}  // namespace dob
