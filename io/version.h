#pragma once
// The program's version: project(VERSION) of the top-level CMakeLists.txt, and when it was built from a git
// checkout, `git describe` of that checkout ("0.1.0 (git 1a2b3c4-dirty)"). Printed by `snakesim --version`,
// written into metrics.json (`snakesim_version`) and trace.h5 (the root attribute `snakesim_version`), and
// Python's `snakesim.__version__` (the release version alone). The definitions are generated at build time
// by cmake/version.cmake.

namespace snakesim {

const char* SnakesimVersion();         // "0.1.0 (git 1a2b3c4)", or "0.1.0" outside a checkout
const char* SnakesimReleaseVersion();  // "0.1.0"

}  // namespace snakesim
