// analyze_benchmark: how long one exact analysis takes on one core.
//
//   BM_AnalyzePaperInterval   Analyze() on examples/paper-interval.json (decoded once, outside
//                             the loop) — the target: median ≤ 1 ms per analysis.
//   BM_HandlePaperInterval    HandleGLower(body, config): decode + Analyze + encode, same body.
//   BM_HandleCorpus           HandleGLower over 1000 distinct interval requests
//                             (tests/load/corpus.h), one per iteration, cycling: each
//                             repetition is one full pass (fixed iteration count).
//   BM_DecodePaperInterval,   the handler's other two stages alone, so that (b) − (a) can be
//   BM_EncodePaperInterval    attributed.
//   BM_AnalyzePaperAffine     Analyze() on examples/paper-affine.json (Edge theorem, 80 edges per loop).
//   BM_EdgeScaling/m          Edge-theorem time for m = 2..7 parameters on a degree-11 loop.
// The numeric path (issue 4):
//   BM_NumericPaperInterval,  Analyze() with method "numeric" (root of ρ(g0) − 1 per loop);
//   BM_NumericPaperAffine     targets: median ≤ 2 ms and ≤ 50 ms.
//   BM_PlotsPaperInterval,    MakePlots() alone at the default point budget (160 per curve),
//   BM_PlotsPaperAffine       on the exact result, with one requested g0 — target ≤ 20 ms.
//   BM_MarginsPaperInterval,  RobustnessMargin() of both loops at 5 bandwidths (1, 10, 25, 100,
//   BM_MarginsPaperAffine     1000; families prepared once) — target ≤ 20 ms.
//   BM_CrossCheckPaperAffine  Analyze() with cross_check (Brent, NLopt, Ipopt per loop).
// The bandwidth window (issue 15, docs/window.md):
//   BM_WindowSection321/n     AnalyzeWindow() on the paper's interval box, DOb order n = 1..4,
//                             W_S = (2s+120)/(s+600) and W_P = (0.5s+10)/(s+0.5) on both loops:
//                             robust stability and nominal performance, exact — target at n = 1:
//                             median ≤ 20 ms.
//   BM_WindowRobustPerformance/n  the same with robust performance on both loops (the squared
//                             condition; no target: the issue asks for the table).
// One iteration is one request; times are per analysis (µs). Each benchmark runs
// kRepetitions times and reports mean/median/stddev/cv/min over them — quote the median.
// A request that does not decode or answer 200 marks the benchmark as errored and makes the
// program exit 1 (the CTest smoke run checks that, never the timings).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "proto/request.h"
#include "proto/response.h"
#include "server/handlers.h"
#include "solvers/analyze.h"
#include "solvers/numeric/plots.h"
#include "solvers/window.h"
#include "tests/load/corpus.h"

namespace {

constexpr int kRepetitions = 5;
constexpr int kCorpusSize = 1000;
bool g_failed = false;  // a benchmark hit a bad request: main() returns 1

void Fail(benchmark::State& state, const std::string& why) {
  g_failed = true;
  state.SkipWithError(why.c_str());
}

constexpr const char* kPaperPath = DOB_SOURCE_DIR "/examples/paper-interval.json";

// The paper's interval case as sent on the wire; empty if the file cannot be read.
const std::string& PaperBody() {
  static const std::string body = [] {
    std::ifstream in(kPaperPath, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }();
  return body;
}

// False (and the benchmark marked as failed) when the example is missing.
bool HavePaperBody(benchmark::State& state) {
  if (!PaperBody().empty()) return true;
  Fail(state, std::string("cannot read ") + kPaperPath);
  return false;
}

// The corpus and whether every request in it answered 200 (checked once, untimed).
struct Corpus {
  std::vector<std::string> bodies;
  std::string error;  // empty: all good
};

const Corpus& TheCorpus() {
  static const Corpus corpus = [] {
    Corpus c;
    c.bodies = dob::load::MakeIntervalCorpus({.count = kCorpusSize});
    const dob::ServiceConfig config;
    for (std::size_t i = 0; i < c.bodies.size() && c.error.empty(); ++i) {
      dob::HttpReply reply = dob::HandleGLower(c.bodies[i], config);
      if (reply.status != 200) {
        c.error = "corpus request " + std::to_string(i) + " answered " + std::to_string(reply.status) + ": " +
                  reply.body.substr(0, 300);
      }
    }
    return c;
  }();
  return corpus;
}

double Min(const std::vector<double>& v) { return v.empty() ? 0 : *std::min_element(v.begin(), v.end()); }

// Analyze() on an example request, decoded once outside the timed loop.
void AnalyzeExample(benchmark::State& state, const std::string& body, const char* name) {
  const dob::ServiceConfig config;
  dob::StatusOr<dob::GLowerRequest> request = dob::DecodeGLowerRequest(body, config.decode);
  if (!request.ok()) return Fail(state, std::string(name) + ": " + request.status().message());
  dob::AnalysisOptions options = config.analysis;
  options.method = request->options.method;
  for (auto _ : state) {
    dob::StatusOr<dob::AnalysisResult> result = dob::Analyze(request->problem, options);
    if (!result.ok()) return Fail(state, "Analyze: " + result.status().message());
    benchmark::DoNotOptimize(result);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_AnalyzePaperInterval(benchmark::State& state) {
  if (!HavePaperBody(state)) return;
  AnalyzeExample(state, PaperBody(), "paper-interval.json");
}

void BM_HandlePaperInterval(benchmark::State& state) {
  if (!HavePaperBody(state)) return;
  const dob::ServiceConfig config;
  const std::string& body = PaperBody();
  for (auto _ : state) {
    dob::HttpReply reply = dob::HandleGLower(body, config);
    if (reply.status != 200) {
      Fail(state, "HandleGLower answered " + std::to_string(reply.status) + ": " + reply.body);
      break;
    }
    benchmark::DoNotOptimize(reply);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_HandleCorpus(benchmark::State& state) {
  const Corpus& corpus = TheCorpus();
  if (!corpus.error.empty()) return Fail(state, corpus.error);
  const dob::ServiceConfig config;
  std::size_t next = 0;
  for (auto _ : state) {
    dob::HttpReply reply = dob::HandleGLower(corpus.bodies[next], config);
    if (reply.status != 200) {
      Fail(state, "corpus request " + std::to_string(next) + " answered " + std::to_string(reply.status));
      break;
    }
    benchmark::DoNotOptimize(reply);
    next = next + 1 == corpus.bodies.size() ? 0 : next + 1;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["corpus"] = static_cast<double>(corpus.bodies.size());
}

void BM_DecodePaperInterval(benchmark::State& state) {
  if (!HavePaperBody(state)) return;
  const dob::ServiceConfig config;
  const std::string& body = PaperBody();
  for (auto _ : state) {
    dob::StatusOr<dob::GLowerRequest> request = dob::DecodeGLowerRequest(body, config.decode);
    if (!request.ok()) {
      Fail(state, "paper-interval.json: " + request.status().message());
      break;
    }
    benchmark::DoNotOptimize(request);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_EncodePaperInterval(benchmark::State& state) {
  if (!HavePaperBody(state)) return;
  const dob::ServiceConfig config;
  dob::StatusOr<dob::GLowerRequest> request = dob::DecodeGLowerRequest(PaperBody(), config.decode);
  if (!request.ok()) return Fail(state, "paper-interval.json: " + request.status().message());
  dob::AnalysisOptions options = config.analysis;
  options.method = request->options.method;
  dob::StatusOr<dob::AnalysisResult> result = dob::Analyze(request->problem, options);
  if (!result.ok()) return Fail(state, "Analyze: " + result.status().message());
  for (auto _ : state) {
    std::string json = dob::EncodeAnalysis(*result, dob::WrittenDegreesOf(request->problem)).value();
    benchmark::DoNotOptimize(json);
  }
  state.SetItemsProcessed(state.iterations());
}

// The paper's affine case (uncertain numerator, 5 parameters, 80 edges per loop), both loops,
// exact Edge theorem — the target: median ≤ 50 ms on one core.
void BM_AnalyzePaperAffine(benchmark::State& state) {
  std::ifstream in(DOB_SOURCE_DIR "/examples/paper-affine.json", std::ios::binary);
  AnalyzeExample(state, std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()),
                 "paper-affine.json");
}

// Edge-theorem scaling in the parameter count m: a degree-11 DOb loop (nominal
// (s+1)³/(s+2)⁵, second-order DOb, PI controller) with the first m plant coefficients ±10 %.
// Counters: edges analysed per loop (m·2^(m−1)).
void BM_EdgeScaling(benchmark::State& state) {
  const int m = static_cast<int>(state.range(0));
  const dob::Polynomial n = dob::Power(dob::Polynomial({1, 1}), 3), d = dob::Power(dob::Polynomial({2, 1}), 5);
  dob::DobProblem p;
  int used = 0;
  const auto range = [&](const dob::Rational& c, bool uncertain) {
    return uncertain ? dob::CoefficientRange{c * dob::Rational(9, 10), c * dob::Rational(11, 10)} : dob::CoefficientRange{c, c};
  };
  for (int k = 0; k <= 3; ++k) {
    const bool uncertain = used < m && k < 2;
    used += uncertain ? 1 : 0;
    p.plant.numerator.ascending.push_back(range(n.coefficient(k), uncertain));
  }
  for (int k = 0; k <= 5; ++k) {
    const bool uncertain = used < m;
    used += uncertain ? 1 : 0;
    p.plant.denominator.ascending.push_back(range(d.coefficient(k), uncertain));
  }
  p.nominal = {n, d};
  p.controller = dob::Controller::Pid(2, 1, 0);
  p.dob.order = 2;
  dob::AnalysisOptions options;
  options.limits.max_edge_parameters = 10;
  options.deadline = dob::Deadline::Never();
  int edges = 0;
  for (auto _ : state) {
    dob::StatusOr<dob::AnalysisResult> result = dob::Analyze(p, options);
    if (!result.ok()) return Fail(state, "Analyze: " + result.status().message());
    edges = std::get<dob::EdgeDetails>(result->outer.found.details).edges;
    benchmark::DoNotOptimize(result);
  }
  state.counters["edges_per_loop"] = edges;
}

std::string ExampleBody(const char* name) {
  std::ifstream in(std::string(DOB_SOURCE_DIR "/examples/") + name, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The example's problem, analysed once (untimed) with `method` and options from `tweak`.
template <class Tweak>
bool AnalyzeOnce(benchmark::State& state, const char* name, Tweak tweak, dob::GLowerRequest* request,
                 dob::AnalysisOptions* options, dob::AnalysisResult* result) {
  const dob::ServiceConfig config;
  dob::StatusOr<dob::GLowerRequest> r = dob::DecodeGLowerRequest(ExampleBody(name), config.decode);
  if (!r.ok()) {
    Fail(state, std::string(name) + ": " + r.status().message());
    return false;
  }
  *request = *r;
  *options = config.analysis;
  options->method = request->options.method;
  tweak(*options);
  dob::StatusOr<dob::AnalysisResult> a = dob::Analyze(request->problem, *options);
  if (!a.ok()) {
    Fail(state, "Analyze: " + a.status().message());
    return false;
  }
  *result = *a;
  return true;
}

void NumericExample(benchmark::State& state, const char* name, bool cross_check) {
  dob::GLowerRequest request;
  dob::AnalysisOptions options;
  dob::AnalysisResult result;
  auto tweak = [&](dob::AnalysisOptions& o) {
    o.method = dob::Method::kNumeric;
    o.cross_check = cross_check;
  };
  if (!AnalyzeOnce(state, name, tweak, &request, &options, &result)) return;
  if (!result.numeric || !result.numeric->g_lower) return Fail(state, std::string(name) + ": no numeric g_lower");
  for (auto _ : state) {
    dob::StatusOr<dob::AnalysisResult> r = dob::Analyze(request.problem, options);
    if (!r.ok()) return Fail(state, "Analyze: " + r.status().message());
    benchmark::DoNotOptimize(r);
  }
  state.counters["margin_evaluations"] =
      static_cast<double>(result.inner.found.numeric()->bound.margin_evaluations + result.outer.found.numeric()->bound.margin_evaluations);
}

void BM_NumericPaperInterval(benchmark::State& state) { NumericExample(state, "paper-interval.json", false); }
void BM_NumericPaperAffine(benchmark::State& state) { NumericExample(state, "paper-affine.json", false); }
void BM_CrossCheckPaperAffine(benchmark::State& state) { NumericExample(state, "paper-affine.json", true); }

void WindowSection321(benchmark::State& state, bool robust) {
  const auto descending = [](std::vector<dob::Rational> c) {
    std::reverse(c.begin(), c.end());
    return dob::Polynomial(std::move(c));
  };
  if (!HavePaperBody(state)) return;
  dob::StatusOr<dob::GLowerRequest> request = dob::DecodeGLowerRequest(PaperBody());
  if (!request.ok()) return Fail(state, "paper-interval.json: " + request.status().message());
  dob::WindowProblem window{request->problem, {}};
  window.problem.dob.order = static_cast<int>(state.range(0));
  const std::vector<dob::Loop> both = {dob::Loop::kInner, dob::Loop::kOuter};
  window.constraints.push_back(
      {dob::UnmodelledDynamics{{descending({2, 120}), descending({1, 600})}}, both});
  window.constraints.push_back(
      {dob::NominalPerformance{{descending({dob::MakeRational(1, 2), 10}), descending({1, dob::MakeRational(1, 2)})}, robust},
       both});
  for (auto _ : state) {
    dob::StatusOr<dob::WindowResult> result = dob::AnalyzeWindow(window, {});
    if (!result.ok()) return Fail(state, "AnalyzeWindow: " + result.status().message());
    benchmark::DoNotOptimize(result->window);
  }
}

void BM_WindowSection321(benchmark::State& state) { WindowSection321(state, false); }
void BM_WindowRobustPerformance(benchmark::State& state) { WindowSection321(state, true); }

void PlotsExample(benchmark::State& state, const char* name) {
  dob::GLowerRequest request;
  dob::AnalysisOptions options;
  dob::AnalysisResult result;
  if (!AnalyzeOnce(state, name, [](dob::AnalysisOptions&) {}, &request, &options, &result)) return;
  dob::PlotOptions plot_options;
  plot_options.at_g0 = {200};
  size_t points = 0;
  for (auto _ : state) {
    dob::PlotData plots = dob::MakePlots(result, plot_options).value();
    points = 0;
    for (const auto* list : {&plots.mikhailov, &plots.z, &plots.margin}) {
      for (const auto& c : *list) points += c.points.size();
    }
    benchmark::DoNotOptimize(plots);
  }
  state.counters["points"] = static_cast<double>(points);
}

void BM_PlotsPaperInterval(benchmark::State& state) { PlotsExample(state, "paper-interval.json"); }
void BM_PlotsPaperAffine(benchmark::State& state) { PlotsExample(state, "paper-affine.json"); }

void MarginsExample(benchmark::State& state, const char* name) {
  dob::GLowerRequest request;
  dob::AnalysisOptions options;
  dob::AnalysisResult result;
  if (!AnalyzeOnce(state, name, [](dob::AnalysisOptions&) {}, &request, &options, &result)) return;
  dob::StatusOr<dob::PreparedMargin> inner = dob::PrepareMargin(result.inner.family);
  dob::StatusOr<dob::PreparedMargin> outer = dob::PrepareMargin(result.outer.family);
  if (!inner.ok() || !outer.ok()) return Fail(state, "PrepareMargin failed");
  for (auto _ : state) {
    for (double g0 : {1.0, 10.0, 25.0, 100.0, 1000.0}) {
      benchmark::DoNotOptimize(dob::RobustnessMargin(*inner, g0));
      benchmark::DoNotOptimize(dob::RobustnessMargin(*outer, g0));
    }
  }
}

void BM_MarginsPaperInterval(benchmark::State& state) { MarginsExample(state, "paper-interval.json"); }
void BM_MarginsPaperAffine(benchmark::State& state) { MarginsExample(state, "paper-affine.json"); }

// Every benchmark: per-analysis times in µs, repeated, aggregates (incl. median) shown.
void Configure(benchmark::internal::Benchmark* b) {
  b->Unit(benchmark::kMicrosecond)
      ->Repetitions(kRepetitions)
      ->DisplayAggregatesOnly(true)
      ->ComputeStatistics("min", Min);
}

BENCHMARK(BM_AnalyzePaperInterval)->Apply(Configure);
BENCHMARK(BM_HandlePaperInterval)->Apply(Configure);
// One repetition is exactly one pass over the corpus, so every repetition averages the same
// 1000 requests (a time-based iteration count would cover a different prefix each time).
BENCHMARK(BM_HandleCorpus)->Apply(Configure)->Iterations(kCorpusSize);
BENCHMARK(BM_DecodePaperInterval)->Apply(Configure);
BENCHMARK(BM_EncodePaperInterval)->Apply(Configure);
BENCHMARK(BM_AnalyzePaperAffine)->Apply(Configure)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NumericPaperInterval)->Apply(Configure);
BENCHMARK(BM_NumericPaperAffine)->Apply(Configure);
BENCHMARK(BM_PlotsPaperInterval)->Apply(Configure);
BENCHMARK(BM_WindowSection321)->Apply(Configure)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WindowRobustPerformance)->Apply(Configure)->DenseRange(1, 4)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PlotsPaperAffine)->Apply(Configure);
BENCHMARK(BM_MarginsPaperInterval)->Apply(Configure);
BENCHMARK(BM_MarginsPaperAffine)->Apply(Configure);
BENCHMARK(BM_CrossCheckPaperAffine)->Apply(Configure)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EdgeScaling)->DenseRange(2, 7)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return g_failed ? 1 : 0;
}
