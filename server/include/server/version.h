// The one version of dob-robust: CMake's project(dob_robust VERSION ...) in the top-level
// CMakeLists.txt, written into a generated header at configure time (cmake/DobVersion.cmake) and
// compiled into both binaries. `dob-server --version`, `dob-analyze --version`, the man pages and
// the server's build-info metric print it; proto/schema/openapi.json's info.version must equal it
// (tests/install/version_test.cc fails otherwise).
#pragma once

#include <string_view>

namespace dob {

// "MAJOR.MINOR.PATCH", e.g. "0.1.0"; a static string, valid for the whole program. Never fails.
std::string_view DobVersion();

}  // namespace dob
