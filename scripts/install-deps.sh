#!/usr/bin/env bash
# Installs the Debian bookworm packages dob-robust needs, only those missing.
# Non-interactive; uses sudo when not root. Usage: scripts/install-deps.sh [--with-load]
set -euo pipefail
packages=(build-essential cmake pkg-config libboost-dev libcgal-dev libgmp-dev libmpfr-dev libmpfi-dev libeigen3-dev
          libnlopt-cxx-dev coinor-libipopt-dev libcpp-httplib-dev nlohmann-json3-dev libgtest-dev
          libbenchmark-dev libgoogle-perftools-dev curl
          chromium fonts-dejavu-core pngquant)  # the dashboard test (tests/dashboard): browser, font, PNG size
# scripts/fuzz.sh: clang 19 (bookworm main) with libFuzzer and the sanitizer runtimes, and its
# llvm-symbolizer for readable reports (scripts/sanitize.sh uses g++ and its libasan/libubsan).
packages+=(clang-19 libclang-rt-19-dev llvm-19)
if [[ "${1:-}" == "--with-load" ]]; then packages+=(wrk); fi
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
