// NLopt and Ipopt adapters (solvers/numeric/optimize.h). Every expected value is a closed form:
// √2 for min x s.t. x² ≥ 2; (3/2, 1/2) for the projection of (2, 1) onto x + y ≤ 2; (1, 1)
// for Rosenbrock; 3 for the least root of (g − 3)(g + 1) on [1, 10].
#include "solvers/numeric/optimize.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "tests/deadline_bounds.h"

namespace dob {
namespace {

using Minimizer = StatusOr<OptimumResult> (*)(const BoxProblem&, const OptimizerOptions&);

struct Backend {
  const char* name;
  Minimizer minimize;
};

std::string BackendName(const ::testing::TestParamInfo<Backend>& info) { return info.param.name; }

// min x s.t. x² − 2 ≥ 0 on [0, 5]: √2.
BoxProblem SqrtTwo() {
  BoxProblem p;
  p.lo = {0};
  p.hi = {5};
  p.objective = [](const std::vector<double>& x) { return x[0]; };
  p.constraints = {[](const std::vector<double>& x) { return x[0] * x[0] - 2; }};
  return p;
}

OptimumResult Solve(Minimizer minimize, const BoxProblem& p, const OptimizerOptions& o = {}) {
  StatusOr<OptimumResult> r = minimize(p, o);
  EXPECT_TRUE(r.ok()) << r.status().message();
  return r.ok() ? *r : OptimumResult{};
}

class OptimizeTest : public ::testing::TestWithParam<Backend> {};

TEST_P(OptimizeTest, LeastPointSatisfyingAConstraint) {
  const OptimumResult r = Solve(GetParam().minimize, SqrtTwo());
  SCOPED_TRACE(r.Summary());
  ASSERT_EQ(r.x.size(), 1u);
  EXPECT_TRUE(r.feasible);
  EXPECT_FALSE(r.exact);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], std::sqrt(2.0), 1e-7);
  EXPECT_EQ(r.value, r.x[0]);  // the callbacks' own value at x
  EXPECT_LE(r.max_violation, OptimizerOptions{}.feasibility_tolerance);
  EXPECT_GT(r.evaluations, 0);
  EXPECT_LE(r.evaluations, OptimizerOptions{}.max_evaluations + 4);
  EXPECT_EQ(r.solver.rfind(GetParam().name, 0), 0u) << r.solver;
}

TEST_P(OptimizeTest, ProjectionOntoAHalfPlane) {
  // min (x − 2)² + (y − 1)² s.t. x + y ≤ 2: the projection of (2, 1), i.e. (3/2, 1/2), f = 1/2.
  BoxProblem p;
  p.lo = {-5, -5};
  p.hi = {5, 5};
  p.objective = [](const std::vector<double>& x) { return (x[0] - 2) * (x[0] - 2) + (x[1] - 1) * (x[1] - 1); };
  p.constraints = {[](const std::vector<double>& x) { return 2 - x[0] - x[1]; }};
  const OptimumResult r = Solve(GetParam().minimize, p);
  SCOPED_TRACE(r.Summary());
  EXPECT_TRUE(r.feasible);
  EXPECT_NEAR(r.x[0], 1.5, 1e-6);
  EXPECT_NEAR(r.x[1], 0.5, 1e-6);
  EXPECT_NEAR(r.value, 0.5, 1e-8);
}

TEST_P(OptimizeTest, RosenbrockOnABox) {
  BoxProblem p;
  p.lo = {-2, -1};
  p.hi = {2, 3};
  p.objective = [](const std::vector<double>& x) {
    return 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1 - x[0]) * (1 - x[0]);
  };
  OptimizerOptions o;
  o.max_evaluations = 4000;
  const OptimumResult r = Solve(GetParam().minimize, p, o);
  SCOPED_TRACE(r.Summary());
  EXPECT_TRUE(r.feasible);
  EXPECT_EQ(r.max_violation, 0);
  EXPECT_NEAR(r.x[0], 1, 1e-6);
  EXPECT_NEAR(r.x[1], 1, 1e-6);
  EXPECT_LT(r.value, 1e-12);
}

TEST_P(OptimizeTest, MinimumOnTheBoundOfTheBox) {
  // min x + y on [1, 2] × [−3, 0]: the corner (1, −3).
  BoxProblem p;
  p.lo = {1, -3};
  p.hi = {2, 0};
  p.objective = [](const std::vector<double>& x) { return x[0] + x[1]; };
  const OptimumResult r = Solve(GetParam().minimize, p);
  SCOPED_TRACE(r.Summary());
  EXPECT_NEAR(r.x[0], 1, 1e-7);
  EXPECT_NEAR(r.x[1], -3, 1e-7);
}

TEST_P(OptimizeTest, InfeasibleProblemIsAResult) {
  BoxProblem p = SqrtTwo();
  p.constraints = {[](const std::vector<double>&) { return -1.0; }};
  StatusOr<OptimumResult> r = GetParam().minimize(p, {});
  ASSERT_TRUE(r.ok()) << r.status().message();
  SCOPED_TRACE(r->Summary());
  EXPECT_FALSE(r->feasible);
  EXPECT_EQ(r->max_violation, 1);
  ASSERT_EQ(r->x.size(), 1u);
  EXPECT_GE(r->x[0], 0);
  EXPECT_LE(r->x[0], 5);
}

TEST_P(OptimizeTest, StabilityShapedOneDimensionalProblem) {
  // c(g) = (g − 3)(g + 1)/(g + 2) >= 0 on [1, 10] holds exactly for g >= 3: min g = 3.
  BoxProblem p;
  p.lo = {1};
  p.hi = {10};
  p.objective = [](const std::vector<double>& g) { return g[0]; };
  p.constraints = {[](const std::vector<double>& g) { return (g[0] - 3) * (g[0] + 1) / (g[0] + 2); }};
  const OptimumResult r = Solve(GetParam().minimize, p);
  SCOPED_TRACE(r.Summary());
  EXPECT_TRUE(r.feasible);
  EXPECT_TRUE(r.converged);
  EXPECT_NEAR(r.x[0], 3, 1e-7);
}

TEST_P(OptimizeTest, FixedVariableIsPassedThrough) {
  // y is fixed at 3 (lo == hi): min (x − 1)² + (y − 2)² → (1, 3).
  BoxProblem p;
  p.lo = {-4, 3};
  p.hi = {4, 3};
  std::atomic<bool> y_moved{false};
  p.objective = [&](const std::vector<double>& x) {
    if (x[1] != 3) y_moved = true;
    return (x[0] - 1) * (x[0] - 1) + (x[1] - 2) * (x[1] - 2);
  };
  const OptimumResult r = Solve(GetParam().minimize, p);
  SCOPED_TRACE(r.Summary());
  EXPECT_NEAR(r.x[0], 1, 1e-6);
  EXPECT_EQ(r.x[1], 3);
  EXPECT_FALSE(y_moved);
}

TEST_P(OptimizeTest, CallbacksOnlySeePointsInTheBox) {
  BoxProblem p = SqrtTwo();
  std::atomic<bool> outside{false};
  p.objective = [&](const std::vector<double>& x) {
    if (x[0] < 0 || x[0] > 5) outside = true;
    return x[0];
  };
  Solve(GetParam().minimize, p);
  EXPECT_FALSE(outside);
}

TEST_P(OptimizeTest, ThrowingObjectiveIsAStatus) {
  BoxProblem p = SqrtTwo();
  p.objective = [](const std::vector<double>& x) -> double {
    if (x[0] < 4) throw std::runtime_error("objective exploded");
    return x[0];
  };
  StatusOr<OptimumResult> r = GetParam().minimize(p, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInternal);
  EXPECT_NE(r.status().message().find("objective exploded"), std::string::npos) << r.status().message();
}

TEST_P(OptimizeTest, ThrowingConstraintIsAStatus) {
  BoxProblem p = SqrtTwo();
  p.constraints = {[](const std::vector<double>&) -> double { throw 42; }};
  StatusOr<OptimumResult> r = GetParam().minimize(p, {});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kInternal);
}

TEST_P(OptimizeTest, InvalidProblemsAreRejected) {
  const auto code = [&](const BoxProblem& p, const OptimizerOptions& o = {}) {
    return GetParam().minimize(p, o).status().code();
  };
  BoxProblem p = SqrtTwo();
  p.hi = {-1};
  EXPECT_EQ(code(p), StatusCode::kInvalidArgument);  // lo > hi
  p = SqrtTwo();
  p.hi = {5, 5};
  EXPECT_EQ(code(p), StatusCode::kInvalidArgument);  // sizes differ
  p = SqrtTwo();
  p.hi = {INFINITY};
  EXPECT_EQ(code(p), StatusCode::kInvalidArgument);
  p = SqrtTwo();
  p.start = {6};
  EXPECT_EQ(code(p), StatusCode::kInvalidArgument);  // start outside the box
  p = SqrtTwo();
  p.objective = nullptr;
  EXPECT_EQ(code(p), StatusCode::kInvalidArgument);
  p = SqrtTwo();
  p.constraints.push_back(nullptr);
  EXPECT_EQ(code(p), StatusCode::kInvalidArgument);
  OptimizerOptions o;
  o.max_evaluations = 0;
  EXPECT_EQ(code(SqrtTwo(), o), StatusCode::kInvalidArgument);
}

TEST_P(OptimizeTest, EvaluationBudgetIsHonoured) {
  BoxProblem p;  // Rosenbrock: far more than 30 evaluations to converge, for either method
  p.lo = {-2, -1};
  p.hi = {2, 3};
  p.objective = [](const std::vector<double>& x) {
    return 100 * (x[1] - x[0] * x[0]) * (x[1] - x[0] * x[0]) + (1 - x[0]) * (1 - x[0]);
  };
  OptimizerOptions o;
  o.max_evaluations = 30;
  const OptimumResult r = Solve(GetParam().minimize, p, o);
  SCOPED_TRACE(r.Summary());
  // Ipopt checks the budget once per iteration: at most one iteration (2n + a few) over.
  EXPECT_LE(r.evaluations, 30 + 8);
  EXPECT_FALSE(r.converged);
}

TEST_P(OptimizeTest, DeadlineStopsASlowObjective) {
  BoxProblem p = SqrtTwo();
  p.objective = [](const std::vector<double>& x) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return x[0];
  };
  OptimizerOptions o;
  o.max_evaluations = 100000;
  o.deadline = Deadline::In(std::chrono::milliseconds(100));
  const auto t0 = std::chrono::steady_clock::now();
  const OptimumResult r = Solve(GetParam().minimize, p, o);
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  SCOPED_TRACE(r.Summary());
  EXPECT_LT(ms, 1000);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("deadline"), std::string::npos);
}

TEST_P(OptimizeTest, DeadlineSpentWaitingForTheLockIsAStatus) {
  // A slow solve holds the library's lock for ~300 ms; a second call with a 50 ms budget
  // gives up waiting for it.
  BoxProblem slow = SqrtTwo();
  std::atomic<bool> started{false};
  slow.objective = [&](const std::vector<double>& x) {
    started = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return x[0];
  };
  OptimizerOptions slow_options;
  slow_options.max_evaluations = 30;
  std::thread holder([&] { GetParam().minimize(slow, slow_options); });
  while (!started) std::this_thread::yield();
  OptimizerOptions o;
  o.deadline = Deadline::In(std::chrono::milliseconds(50));
  const auto start = std::chrono::steady_clock::now();
  StatusOr<OptimumResult> r = GetParam().minimize(SqrtTwo(), o);
  const double ms = testing::MillisecondsSince(start);
  holder.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(r.status().message().find("lock"), std::string::npos) << r.status().message();
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

// A run holds the library's lock for about a second; a second call whose client leaves after
// 50 ms stops waiting within a slice (20 ms) of that — long before the lock is free — and says
// why. (A wait until the deadline's time point alone would sit out the whole second, then run.)
TEST_P(OptimizeTest, CancellationEndsTheWaitForTheLock) {
  BoxProblem slow = SqrtTwo();
  std::atomic<bool> started{false};
  slow.objective = [&](const std::vector<double>& x) {
    started = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(40));
    return x[0];
  };
  OptimizerOptions slow_options;
  slow_options.max_evaluations = 30;  // NLopt all 30, Ipopt about 25 before it converges
  std::thread holder([&] { GetParam().minimize(slow, slow_options); });
  while (!started) std::this_thread::yield();
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  OptimizerOptions o;
  o.deadline = Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancelled->store(true);
  });
  const auto start = std::chrono::steady_clock::now();
  StatusOr<OptimumResult> r = GetParam().minimize(SqrtTwo(), o);
  const double ms = testing::MillisecondsSince(start);
  client.join();
  holder.join();
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().code(), StatusCode::kDeadlineExceeded);
  EXPECT_NE(r.status().message().find("client went away"), std::string::npos) << r.status().message();
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

// A cancellation during the run stops it at the next evaluation: a result (not converged), like
// a deadline passing there.
TEST_P(OptimizeTest, CancellationStopsARun) {
  BoxProblem p = SqrtTwo();
  p.objective = [](const std::vector<double>& x) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    return x[0];
  };
  auto cancelled = std::make_shared<std::atomic<bool>>(false);
  OptimizerOptions o;
  o.max_evaluations = 100000;
  o.deadline = Deadline::At(Deadline::Clock::now() + std::chrono::hours(1), cancelled);
  std::thread client([cancelled] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    cancelled->store(true);
  });
  const auto start = std::chrono::steady_clock::now();
  const OptimumResult r = Solve(GetParam().minimize, p, o);
  const double ms = testing::MillisecondsSince(start);
  client.join();
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("cancelled"), std::string::npos) << r.message;
  EXPECT_LT(ms, 50.0 + static_cast<double>(testing::kDeadlineSlack.count()));
}

INSTANTIATE_TEST_SUITE_P(Optimize, OptimizeTest,
                         ::testing::Values(Backend{"nlopt", &MinimizeNlopt}, Backend{"ipopt", &MinimizeIpopt}),
                         BackendName);

TEST(OptimizeNlopt, SameSeedSameAnswer) {
  // Multimodal (Rastrigin-like, many local minima), so the global stage's randomness matters.
  BoxProblem p;
  p.lo = {-5, -5};
  p.hi = {5, 5};
  p.objective = [](const std::vector<double>& x) {
    double f = 20;
    for (double xi : x) f += xi * xi - 10 * std::cos(2 * std::numbers::pi * xi);
    return f;
  };
  p.constraints = {[](const std::vector<double>& x) { return x[0] + x[1] - 1; }};
  OptimizerOptions o;
  o.seed = 7;
  const OptimumResult a = Solve(&MinimizeNlopt, p, o);
  const OptimumResult b = Solve(&MinimizeNlopt, p, o);
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.value, b.value);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(OptimizeNlopt, SameSeedSameAnswerUnderConcurrency) {
  BoxProblem p = SqrtTwo();
  OptimizerOptions o;
  o.seed = 3;
  const OptimumResult reference = Solve(&MinimizeNlopt, p, o);
  std::vector<OptimumResult> results(4);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      OptimizerOptions other = o;
      other.seed = t % 2 == 0 ? o.seed : 100 + t;  // interleave runs with other seeds
      StatusOr<OptimumResult> r = MinimizeNlopt(p, other);
      if (r.ok()) results[t] = *r;
    });
  }
  for (auto& th : threads) th.join();
  EXPECT_EQ(results[0].x, reference.x);
  EXPECT_EQ(results[2].x, reference.x);
}

std::atomic<bool> ipopt_threads_running{false};

TEST(OptimizeIpopt, ConcurrentSolvesAreSerialisedAndCorrect) {
  // 4 threads × 5 solves of the √2 problem at once: behind the adapter's lock every answer is
  // right. Without it Ipopt 3.11's MUMPS aborts the process ("MPI_ABORT called") through
  // exit(0), which CTest would count as a pass: make such an exit fail instead.
  std::atexit([] {
    if (ipopt_threads_running) std::_Exit(1);
  });
  ipopt_threads_running = true;
  constexpr int kThreads = 4, kRuns = 5;
  std::atomic<int> correct{0}, failed{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int k = 0; k < kRuns; ++k) {
        StatusOr<OptimumResult> r = MinimizeIpopt(SqrtTwo(), {});
        if (r.ok() && r->feasible && r->converged && std::abs(r->x[0] - std::sqrt(2.0)) < 1e-7) {
          ++correct;
        } else {
          ++failed;
        }
      }
    });
  }
  for (auto& th : threads) th.join();
  ipopt_threads_running = false;
  EXPECT_EQ(correct, kThreads * kRuns);
  EXPECT_EQ(failed, 0);
}

TEST(OptimizeBoth, AgreeOnTheStabilityShapedProblem) {
  BoxProblem p;
  p.lo = {1};
  p.hi = {10};
  p.objective = [](const std::vector<double>& g) { return g[0]; };
  p.constraints = {[](const std::vector<double>& g) { return (g[0] - 3) * (g[0] + 1) / (g[0] + 2); }};
  const OptimumResult a = Solve(&MinimizeNlopt, p);
  const OptimumResult b = Solve(&MinimizeIpopt, p);
  EXPECT_NEAR(a.x[0], b.x[0], 1e-7) << a.Summary() << "\n" << b.Summary();
}

}  // namespace
}  // namespace dob
