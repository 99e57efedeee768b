#!/usr/bin/env bash
# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (CMake option SNAKESIM_SANITIZE):
# configures and builds ./build-asan and runs ctest there. Any ASan or UBSan report fails the test that
# triggered it (UBSan: -fno-sanitize-recover=undefined, so it aborts). CI runs it after scripts/test.sh
# (.ci/run); locally: `bash scripts/test_sanitize.sh` (after scripts/setup.sh).
#
# Flags: -O1 -g1 (ASan's recommended optimisation, line tables for the reports) and no NDEBUG, so that
# Eigen's own assertions (sizes, indices) are checked too.
#
# Leaks: LeakSanitizer stays on for everything. scripts/lsan.supp hides only reports whose allocation stack
# passes through the system's graphics libraries (Mesa/OSMesa, LLVM, GLFW, X11), which the offscreen and
# window tests load and which keep allocations for the life of the process.
#
# Excluded (all run by scripts/test.sh in the normal build), with the reason:
#   e2e_gui: the whole app under Xvfb driven by wall-clock key timing; under ASan the frames are several
#     times slower and the timed key taps land in the wrong frames.
#   Cases/PaperRightTurn.*, Estimation.Case1RightTurnWithEkf…, Estimation.Case2Unmeasured…: 100-s paper runs,
#     about a minute each under ASan; the same code runs in the short runs, the EKF tests, the soak smoke
#     test and the fuzz and extremes tests.
#   reproduction_sample, docs_site: the sample reruns three 100-150 s runs with the EKF (seconds in the
#     Release build, minutes under ASan) to compare the docs' numbers, which the Release suite does; the
#     site build runs no snakesim code.
# Run without LeakSanitizer (ASan and UBSan on): e2e_script_window, e2e_config, e2e_window_ux and
# e2e_window_timeline, which
#   open a real GLX window under Xvfb. Mesa's GLX driver keeps a few small blocks (2 × 56 bytes) that LSan
#   reports with a stack it cannot unwind (no frame pointers), so they cannot be suppressed by library; with
#   the slow unwinder the window runs past the tests' time limits.
# Not built here: the Python module and its pytest suite (SNAKESIM_PYTHON is OFF by default with
#   SNAKESIM_SANITIZE): an ASan-instrumented extension cannot be loaded by the uninstrumented python3 without
#   preloading libasan into the interpreter. The C++ it binds (Session, batch/, io/) runs here through the
#   GoogleTest suites; scripts/test.sh runs the Python tests.
# Stack: 64 MB (ulimit -s). The fuzz test serialises its own mutants with nlohmann::json's recursive dump(),
#   up to ~6000 levels deep; ASan's redzones make each level ~2.8 KB of stack, past the default 8 MB.
# Prints the step's wall time at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
jobs=$(nproc)
cmake -S . -B build-asan -DSNAKESIM_SANITIZE=ON -DSNAKESIM_TESTS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" > /dev/null
cmake --build build-asan -j"$jobs"
built=$(date +%s)

export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:halt_on_error=1:strict_string_checks=1:detect_stack_use_after_return=0:check_initialization_order=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$PWD/scripts/lsan.supp:print_suppressions=0"
ulimit -s 65536 2>/dev/null || echo "test_sanitize: cannot raise the stack limit to 64 MB (hard limit $(ulimit -Hs)); the fuzz test may overflow"
window='^(e2e_script_window|e2e_config|e2e_window_ux|e2e_window_timeline|e2e_window_live)$'
exclude='^(reproduction_sample|docs_site|e2e_gui|e2e_script_window|e2e_config|e2e_window_ux|e2e_window_timeline|e2e_window_live|Cases/PaperRightTurn\..*|Estimation\.Case1RightTurnWithEkf.*|Estimation\.Case2Unmeasured.*|LongBodies\.RightTurn.*)$'
cd build-asan
status=0
ctest --output-on-failure -j"$jobs" --timeout 1500 -E "$exclude" || status=1
ASAN_OPTIONS="${ASAN_OPTIONS/detect_leaks=1/detect_leaks=0}" ctest --output-on-failure --timeout 300 -R "$window" ||
  status=1
end=$(date +%s)
echo "sanitizer step: build $((built - start)) s, tests $((end - built)) s, total $((end - start)) s"
exit $status
