// deadline_slack: how late a request answers 504 after its deadline (docs/api.md "Limits").
//
// The deadline is checked between steps, never inside one, so a request that runs out of time
// answers late by the longest step it was in when the time point passed. This program builds
// the worst limit-sized requests we know of — degree 40 in s, 12 parameters, a free parameter
// of degree 40, interval, affine (7 Edge-theorem parameters) and polynomial families, g-lower
// requests with an order-6 DOb, with at_g0, margins, cross_check and plots, and expressions at
// the expansion budget — runs each through its handler (decode → analyse → encode, as the
// server does) under deadlines of 100, 500 and 2000 ms, and prints one row per run:
//
//   input  deadline  status  elapsed_ms  overrun_ms  cpu_ms   (deadline in ms)
//
// overrun = elapsed − deadline for a 504 (a request answered before its deadline shows "-").
// cpu_ms is the thread's CPU time: on a loaded machine the wall-clock overrun of a step is its
// CPU time times the load. Nothing here asserts: it is a measurement (the bounds are asserted by
// tests/solvers and tests/server with deterministic inputs). Usage:
//   deadline_slack [--deadlines 100,500,2000] [--phases N] [--only SUBSTRING] [--repeat N]
// --phases N: first run each input with a 10-minute deadline; one that answers in T ms is then
// run with deadlines T·i/N for i = 1 … N−1, so that the time point falls in each of its stages
// in turn (an input that does not finish in 10 minutes is skipped).
// Exit status 1 when a request answers neither 200 nor 504 (an input that no longer means what
// it says), 0 otherwise.
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "base/deadline.h"
#include "server/family_handler.h"
#include "server/handlers.h"

namespace {

using Clock = std::chrono::steady_clock;

struct Input {
  std::string name;
  std::string body;
  bool family = false;  // POST /v1/family, else /v1/g-lower
};

std::string Binomial(int n, int k) {
  long double c = 1;
  for (int i = 1; i <= k; ++i) c = c * (n - k + i) / i;
  std::ostringstream out;
  out.precision(0);
  out << std::fixed << c;
  return out.str();
}

// Degree n in s: the coefficient of s^k is C(n,k)·(g+1)^e(k) + g²·(k mod 3), e(k) = min(n − k,
// free_degree) (the family of /tmp/fam3.json in the issue, generalised), plus `extra(k)`; without
// a free parameter (free_json empty) C(n,k) + extra(k), and with `square` false no g² term.
// Descending on the wire.
std::string FamilyBody(int n, int free_degree, const std::function<std::string(int)>& extra,
                       const std::string& parameters, const std::string& free_json, bool square = true) {
  std::string coefficients;
  for (int k = n; k >= 0; --k) {
    std::string c = Binomial(n, k);
    if (!free_json.empty()) c += "*(g+1)^" + std::to_string(std::min(n - k, free_degree));
    if (!free_json.empty() && square) c += " + g^2*" + std::to_string(k % 3);
    c += extra(k);
    coefficients += (coefficients.empty() ? "" : ", ") + std::string("\"") + c + "\"";
  }
  return "{\"coefficients\": [" + coefficients + "], \"parameters\": {" + parameters + "}" +
         (free_json.empty() ? std::string() : ", \"free\": " + free_json) + "}";
}

std::string Parameters(int m, const char* lo, const char* hi) {
  std::string out;
  for (int j = 0; j < m; ++j) {
    out += (j ? ", " : "") + std::string("\"q") + std::to_string(j) + "\": [\"" + lo + "\", \"" + hi + "\"]";
  }
  return out;
}

const char* kFreeFromMinus5 = "{\"name\": \"g\", \"range\": [-5, null]}";

std::vector<Input> Inputs() {
  std::vector<Input> out;
  // Interval families: q_k on the 12 lowest coefficients (each in one coefficient, linearly).
  const auto interval = [](int k) { return k < 12 ? " + q" + std::to_string(k) : std::string(); };
  out.push_back({"family interval n=30 g-degree 30 (the issue's)", FamilyBody(30, 30, interval, Parameters(12, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family interval n=40 g-degree 40", FamilyBody(40, 40, interval, Parameters(12, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family interval n=40 g-degree 2", FamilyBody(40, 2, interval, Parameters(12, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family interval n=40 no free", FamilyBody(40, 0, interval, Parameters(12, "-1/10", "1/10"), ""), true});
  // Affine families: 7 parameters, each in two coefficients (so not interval): the Edge theorem,
  // 448 edges.
  const auto affine = [](int k) {
    std::string e;
    for (int j = 0; j < 7; ++j) {
      if (k == j || k == j + 9) e += " + " + std::to_string(1 + (k + j) % 2) + "*q" + std::to_string(j);
    }
    return e;
  };
  out.push_back({"family affine(7) n=40 g-degree 40", FamilyBody(40, 40, affine, Parameters(7, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family affine(7) n=20 g-degree 20", FamilyBody(20, 20, affine, Parameters(7, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family affine(7) n=12 g-degree 3", FamilyBody(12, 3, affine, Parameters(7, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family affine(7) n=40 no free", FamilyBody(40, 0, affine, Parameters(7, "-1/10", "1/10"), ""), true});
  // Smaller ones that finish in seconds: with --phases the deadline falls in each of their stages.
  out.push_back({"family interval n=20 g-degree 20", FamilyBody(20, 20, interval, Parameters(12, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family affine(7) n=9 g-degree 2", FamilyBody(9, 2, affine, Parameters(7, "-1/10", "1/10"), kFreeFromMinus5), true});
  out.push_back({"family affine(7) n=12 no free", FamilyBody(12, 0, affine, Parameters(7, "-1/10", "1/10"), ""), true});
  // Polynomial dependence (q_j² and products) on (s + g + 1)^40, robustly stable for g ≥ 0: the
  // worst-case search runs in full at g = 0, 1, 10, 100 (no counterexample to stop it).
  const auto polynomial = [](int k) {
    return k < 12 ? " + q" + std::to_string(k) + "^2 + q" + std::to_string(k) + "*q" + std::to_string((k + 1) % 12)
                  : std::string();
  };
  out.push_back({"family polynomial(12) n=12 g-degree 12 (search)",
                 FamilyBody(12, 12, polynomial, Parameters(12, "-1/1000", "1/1000"), "{\"name\": \"g\", \"range\": [0, null]}", false),
                 true});
  out.push_back({"family polynomial(12) n=40 g-degree 40 (search)",
                 FamilyBody(40, 40, polynomial, Parameters(12, "-1/1000", "1/1000"), "{\"name\": \"g\", \"range\": [0, null]}", false),
                 true});
  // Expressions at the expansion budget: (q0+…+q4+1)^13 is 8,568 terms, ~140,000 units each;
  // six of them are most of the request's 1,000,000 units.
  const auto costly = [](int k) { return k < 6 ? std::string(" + (q0+q1+q2+q3+q4+1)^13") : std::string(); };
  out.push_back({"family expansion budget n=40", FamilyBody(40, 4, costly, Parameters(5, "-1/1000", "1/1000"), kFreeFromMinus5), true});

  return out;
}

// integer·tenths/10 as an exact decimal ("35" and 9 → "31.5").
std::string Scaled(const std::string& integer, int tenths) {
  std::string digits = std::to_string(std::stoll(integer) * tenths);
  if (digits.size() < 2) digits = "0" + digits;
  return digits.substr(0, digits.size() - 1) + "." + digits.substr(digits.size() - 1);
}

// g-lower: nominal 1/(s+1)^degree (or (s+2)/(s+1)^degree), the plant's `uncertain` lowest
// denominator coefficients ±10 % (and, with `numerator_uncertain`, both numerator coefficients),
// a PID and a DOb of `order`; `tail` adds members. With order ≥ 2 the loops are affine (each
// denominator coefficient multiplies (s+g0)^n − g0^n); order 1 keeps them interval.
std::string GLowerBody(int degree, int uncertain, bool numerator_uncertain, int order, const std::string& tail) {
  std::string den, nominal;
  for (int k = degree; k >= 0; --k) {
    const std::string c = Binomial(degree, k);
    nominal += (nominal.empty() ? "" : ", ") + c;
    den += (den.empty() ? "" : ", ") + (k < uncertain ? "[" + Scaled(c, 9) + ", " + Scaled(c, 11) + "]" : c);
  }
  const std::string numerator = numerator_uncertain ? "[[0.9, 1.1], [1.8, 2.2]]" : "[1]";
  const std::string nominal_numerator = numerator_uncertain ? "[1, 2]" : "[1]";
  return "{\"plant\": {\"numerator\": " + numerator + ", \"denominator\": [" + den + "]}, \"nominal\": {\"numerator\": " +
         nominal_numerator + ", \"denominator\": [" + nominal + "]}, \"controller\": {\"pid\": {\"kp\": 10, \"ki\": 3, \"kd\": 1}}, " +
         "\"dob\": {\"order\": " + std::to_string(order) + "}" + tail + "}";
}

std::vector<Input> GLowerInputs() {
  std::string at, margins;
  for (int i = 1; i <= 100; ++i) {
    at += (i > 1 ? ", " : "") + std::to_string(i * 7);
    margins += (i > 1 ? ", " : "") + std::to_string(i * 3);
  }
  const std::string everything = ", \"at_g0\": [" + at + "], \"margins\": {\"g0\": [" + margins +
                                 "]}, \"cross_check\": true, \"plots\": {\"points\": 2000}";
  const std::string hull = ", \"method\": \"kharitonov\"";
  return {
      {"g-lower interval(12) degree 38+1 order-1 DOb", GLowerBody(38, 12, false, 1, ""), false},
      {"g-lower interval(12) degree 38+1, at_g0/margins/cross_check/plots", GLowerBody(38, 12, false, 1, everything), false},
      {"g-lower hull(12) degree 33+6 order-6 DOb (kharitonov)", GLowerBody(33, 12, false, 6, hull), false},
      {"g-lower hull(12) degree 33+6, at_g0/margins/cross_check/plots", GLowerBody(33, 12, false, 6, hull + everything), false},
      {"g-lower hull(12) degree 12+6, at_g0/margins/cross_check/plots", GLowerBody(12, 12, false, 6, hull + everything), false},
      {"g-lower affine(7) degree 32+6 (Edge)", GLowerBody(32, 5, true, 6, ""), false},
      {"g-lower affine(7) degree 20+6 (Edge)", GLowerBody(20, 5, true, 6, ""), false},
      {"g-lower affine(7) degree 8+6 (Edge)", GLowerBody(8, 5, true, 6, ""), false},
      {"g-lower affine(7) degree 8+6 (Edge), at_g0/margins/cross_check/plots", GLowerBody(8, 5, true, 6, everything), false},
      {"g-lower affine(7) degree 6+2 (Edge), at_g0/margins/cross_check/plots", GLowerBody(6, 5, true, 2, everything), false},
      {"g-lower interval(12) degree 20+1, at_g0/margins/cross_check/plots", GLowerBody(20, 12, false, 1, everything), false},
  };
}

double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<int> deadlines = {100, 500, 2000};
  std::string only;
  int repeat = 1, phases = 0;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--deadlines") {
      deadlines.clear();
      std::stringstream in(value);
      for (std::string part; std::getline(in, part, ',');) deadlines.push_back(std::stoi(part));
    } else if (flag == "--only") {
      only = value;
    } else if (flag == "--repeat") {
      repeat = std::max(1, std::stoi(value));
    } else if (flag == "--phases") {
      phases = std::max(2, std::stoi(value));
    } else {
      std::fprintf(stderr, "usage: deadline_slack [--deadlines 100,500,2000] [--phases N] [--only SUBSTRING] [--repeat N]\n");
      return 2;
    }
  }
  std::vector<Input> inputs = Inputs();
  for (auto& g : GLowerInputs()) inputs.push_back(std::move(g));
  dob::ServiceConfig config;
  bool unexpected = false;
  std::printf("%-70s %8s %6s %10s %10s %8s\n", "input", "deadline", "status", "elapsed_ms", "overrun_ms", "cpu_ms");
  double worst = 0;
  std::string worst_at;
  // One run under a deadline of `ms`; the elapsed time (ms), or −1 for an unexpected answer.
  const auto run = [&](const Input& input, int ms) {
    const double cpu0 = CpuMs();
    const Clock::time_point start = Clock::now();
    const dob::Deadline deadline = dob::Deadline::In(std::chrono::milliseconds(ms));
    const dob::HttpReply reply =
        input.family ? dob::HandleFamily(input.body, config, deadline) : dob::HandleGLower(input.body, config, deadline);
    const double elapsed = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    const double cpu = CpuMs() - cpu0;
    char overrun[32] = "-";
    if (reply.status == 504) {
      std::snprintf(overrun, sizeof overrun, "%.1f", elapsed - ms);
      if (elapsed - ms > worst) {
        worst = elapsed - ms;
        worst_at = input.name + " at " + std::to_string(ms) + " ms";
      }
    }
    std::printf("%-70s %8d %6d %10.1f %10s %8.1f\n", input.name.c_str(), ms, reply.status, elapsed, overrun, cpu);
    std::fflush(stdout);
    if (reply.status != 200 && reply.status != 504) {
      unexpected = true;
      std::printf("  unexpected answer: %s\n", reply.body.substr(0, 400).c_str());
      return -1.0;
    }
    return reply.status == 200 ? elapsed : -2.0;
  };
  for (const Input& input : inputs) {
    if (!only.empty() && input.name.find(only) == std::string::npos) continue;
    std::vector<int> list = deadlines;
    if (phases > 0) {
      const double total = run(input, 600000);
      if (total < 0) continue;
      list.clear();
      for (int i = 1; i < phases; ++i) list.push_back(std::max(1, static_cast<int>(total * i / phases)));
    }
    for (int ms : list) {
      for (int r = 0; r < repeat; ++r) run(input, ms);
    }
  }
  std::printf("worst overrun: %.1f ms (%s)\n", worst, worst_at.empty() ? "no 504" : worst_at.c_str());
  return unexpected ? 1 : 0;
}
