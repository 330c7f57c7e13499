# dob-robust: exact robust-stability bounds for disturbance-observer loops.
# Top level finds packages and adds the modules; each module is one library target
# (dob::base <- dob::polynomial <- dob::core <- dob::solvers <- dob::proto <- dob::server), each with its
# public headers in <module>/include/<module>/ and its private ones under <module>/src/.
cmake_minimum_required(VERSION 3.25)
project(dob_robust VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(DOB_BUILD_TESTS "Build the test suite" ON)
option(DOB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# Assurance (scripts/sanitize.sh, scripts/fuzz.sh): AddressSanitizer + UndefinedBehaviorSanitizer
# for every target; DOB_FUZZ (clang only) adds libFuzzer coverage and the harnesses of tests/fuzz.
option(DOB_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
option(DOB_FUZZ "Build the libFuzzer harnesses of tests/fuzz (clang; implies DOB_SANITIZE)" OFF)

find_package(PkgConfig REQUIRED)
find_package(Boost 1.74 REQUIRED)                # header-only: small_vector (polynomial/multi_polynomial.h)
find_package(CGAL 5.5 REQUIRED)                 # header-only; only polynomial/src/elimination.cc includes it
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp gmpxx)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
find_library(MPFI_LIBRARY mpfi REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Threads REQUIRED)
# tcmalloc (gperftools): the exact engine allocates many small GMP numbers; tcmalloc serves them
# about 20-25% faster than glibc's malloc (docs/performance.md). Linked into the binaries only.
find_library(TCMALLOC_LIBRARY NAMES tcmalloc_minimal libtcmalloc_minimal.so.4)
if(TCMALLOC_LIBRARY)
  set(DOB_FAST_MALLOC ${TCMALLOC_LIBRARY})
else()
  message(WARNING "tcmalloc_minimal not found (Debian: libgoogle-perftools-dev): using the system malloc")
  set(DOB_FAST_MALLOC "")
endif()
if(DOB_SANITIZE OR DOB_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  set(DOB_FAST_MALLOC "")  # ASan replaces malloc; tcmalloc must not
endif()
if(DOB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DOB_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link -Wno-unknown-warning-option)  # GCC-only -Wno-… flags
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports a false -Wrestrict inside std::string concatenation (GCC bug 105329).
  add_compile_options(-Wno-restrict)
endif()

include(cmake/DobHelpers.cmake)
include(cmake/DobVersion.cmake)  # dob::version: DobVersion() (server/version.h) from project(VERSION)

add_subdirectory(base)
add_subdirectory(polynomial)
add_subdirectory(core)
add_subdirectory(solvers)
add_subdirectory(proto)
add_subdirectory(server)
target_link_libraries(dob_server PUBLIC dob::version)
target_link_libraries(dob-analyze PRIVATE nlohmann_json::nlohmann_json)  # reads its problems' detail and pointer
include(cmake/DobInstall.cmake)  # man pages from --help; install(): bin, share/man/man1, share/dob-robust/examples

# Test-only packages are looked for only when the tests are built, so that a serving build
# (scripts/serve.sh: -DDOB_BUILD_TESTS=OFF -DDOB_BUILD_BENCHMARKS=OFF) configures without them;
# Google Benchmark is found in tests/benchmarks, with DOB_BUILD_BENCHMARKS.
if(DOB_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)  # the HTTP tests' client
  add_subdirectory(tests)
  add_subdirectory(tests/install)  # the version, the install tree, the documented scale-out recipes and the README examples
endif()
if(DOB_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
