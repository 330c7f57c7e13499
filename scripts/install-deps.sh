#!/usr/bin/env bash
# Installs the Debian bookworm packages dob-robust needs, only those missing. Non-interactive;
# uses sudo when not root.
# Usage: scripts/install-deps.sh [--serve] [--with-load]
#   --serve      only what building and serving need (scripts/serve.sh: a Release build without
#                tests, -DDOB_BUILD_TESTS=OFF -DDOB_BUILD_BENCHMARKS=OFF)
#   (default)    that and everything the tests use (scripts/test.sh)
#   --with-load  also what tests/load uses: wrk (load), linux-perf (profile_server.sh), python3
#                (background.py, perf_buckets.py) and git (run_ab.sh's worktree of the base build)
set -euo pipefail
serve_only=0
load=0
for arg in "$@"; do
  case "$arg" in
    --serve) serve_only=1 ;;
    --with-load) load=1 ;;
    *) echo "usage: scripts/install-deps.sh [--serve] [--with-load]" >&2; exit 2 ;;
  esac
done

# Building and serving: the compiler and build tools, the libraries the binaries link (Boost,
# CGAL with GMP/MPFR/MPFI, Eigen, NLopt, Ipopt, nlohmann-json, tcmalloc) and curl for the
# README's first example.
serve=(build-essential cmake pkg-config libboost-dev libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libeigen3-dev
       libnlopt-cxx-dev coinor-libipopt-dev nlohmann-json3-dev libgoogle-perftools-dev curl)
# The tests: GoogleTest and Google Benchmark; cpp-httplib, the HTTP tests' client (the server
# itself is Boost.Beast, in libboost-dev); the dashboard test (tests/dashboard: browser, font,
# PNG size); scripts/fuzz.sh (clang 19 with libFuzzer and the sanitizer runtimes, and its
# llvm-symbolizer; scripts/sanitize.sh uses g++'s libasan/libubsan); the README's scale-out
# recipes (GNU parallel, tests/install); the reverse-proxy test (nginx-light, openssl); the
# install test's man page rendering (man-db) and peak-memory measurement (time).
tests=(libgtest-dev libbenchmark-dev libcpp-httplib-dev chromium fonts-dejavu-core pngquant clang-19 libclang-rt-19-dev llvm-19
       parallel nginx-light openssl man-db time)

packages=("${serve[@]}")
if (( serve_only == 0 )); then packages+=("${tests[@]}"); fi
if (( load == 1 )); then packages+=(wrk linux-perf python3 git); fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if (( ${#missing[@]} == 0 )); then
  echo "install-deps: all packages present"
  exit 0
fi
sudo=""
if (( EUID != 0 )); then sudo="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
