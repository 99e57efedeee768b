#pragma once
// A test that needs an optional program or library that is missing fails, naming the Debian package and the
// command that installs it; it skips instead only when SNAKESIM_ALLOW_MISSING_PACKAGES=1 is set, an explicit
// opt-out that CI never sets (docs/contributing.md, "Tests that need optional packages").
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

namespace snakesim::test {

inline bool AllowMissingPackages() {
  const char* a = std::getenv("SNAKESIM_ALLOW_MISSING_PACKAGES");
  return a && std::string(a) == "1";
}

inline std::string MissingPackageMessage(const std::string& what, const std::string& package) {
  return what + " is missing: install the Debian package '" + package + "' (apt-get install " + package +
         ", or bash scripts/setup.sh)";
}

}  // namespace snakesim::test

// Returns from the test (failed, or skipped under the opt-out) when `have` is false.
#define SNAKESIM_REQUIRE_PACKAGE(have, what, package)                          \
  do {                                                                         \
    if (!(have)) {                                                             \
      if (::snakesim::test::AllowMissingPackages())                            \
        GTEST_SKIP() << ::snakesim::test::MissingPackageMessage(what, package) \
                     << "; skipped (SNAKESIM_ALLOW_MISSING_PACKAGES=1)";       \
      GTEST_FAIL() << ::snakesim::test::MissingPackageMessage(what, package)   \
                   << " (SNAKESIM_ALLOW_MISSING_PACKAGES=1 skips instead)";    \
    }                                                                          \
  } while (0)
