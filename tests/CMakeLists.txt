# The tests (SNAKESIM_TESTS: AUTO builds them when GoogleTest is installed; ON, as scripts/test.sh sets it,
# requires every package they use).
find_package(GTest QUIET)
if(NOT GTest_FOUND)
  snakesim_optional_missing(SNAKESIM_TESTS GoogleTest "libgtest-dev libgmock-dev")
endif()
include(GoogleTest)
file(GLOB SNAKESIM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
add_executable(snakesim_tests ${SNAKESIM_TEST_SOURCES})
target_link_libraries(snakesim_tests PRIVATE snakesim_ui snakesim_figure snakesim_batch snakesim_session snakesim_io snakesim_sim GTest::gtest_main Threads::Threads)
target_compile_options(snakesim_tests PRIVATE ${SNAKESIM_WARNINGS})
# The test files are compiled seven to a file (SNAKESIM_UNITY): file-local helpers need names of their own
# across files, and helpers that several files use belong in tests/test_support.h.
snakesim_unity(snakesim_tests 7)
target_compile_definitions(snakesim_tests PRIVATE SNAKESIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                                  SNAKESIM_BINARY_DIR="${PROJECT_BINARY_DIR}")
gtest_discover_tests(snakesim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# The tests that run the snakesim executable (tests/cli/): a test binary of their own, which ctest gives the
# executable's path in SNAKESIM_EXE. Building it builds snakesim; without the executable the tests fail.
file(GLOB SNAKESIM_CLI_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_*.cpp)
add_executable(snakesim_cli_tests ${SNAKESIM_CLI_TEST_SOURCES})
target_link_libraries(snakesim_cli_tests PRIVATE snakesim_session snakesim_io snakesim_sim GTest::gtest_main)
target_compile_options(snakesim_cli_tests PRIVATE ${SNAKESIM_WARNINGS})
snakesim_unity(snakesim_cli_tests 7)
add_dependencies(snakesim_cli_tests snakesim)
gtest_discover_tests(snakesim_cli_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 600 ENVIRONMENT "SNAKESIM_EXE=$<TARGET_FILE:snakesim>")
# The headless renderer (OSMesa) for the screenshot tests (tests/test_ui_screenshots.cpp).
target_link_libraries(snakesim_tests PRIVATE snakesim_headless)
# The per-user settings of the window (tests/test_ui_user_config.cpp).
target_sources(snakesim_tests PRIVATE ${PROJECT_SOURCE_DIR}/app/user_config.cpp)
# The interactive window end to end, under Xvfb when there is no display (tests/e2e_gui.sh).
add_test(NAME e2e_gui COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_gui.sh $<TARGET_FILE:snakesim>
                              ${CMAKE_CURRENT_BINARY_DIR}/e2e_gui)
set_tests_properties(e2e_gui PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
# The same script in the window and headless gives the same picture (tests/e2e_script_window.sh).
add_test(NAME e2e_script_window COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_script_window.sh $<TARGET_FILE:snakesim>
                                        ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_script_window)
set_tests_properties(e2e_script_window PROPERTIES TIMEOUT 90 RUN_SERIAL TRUE)
# The window's size and panel layout persist in the user config directory, unscaled on HiDPI
# (tests/e2e_config.sh).
add_test(NAME e2e_config COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_config.sh $<TARGET_FILE:snakesim>
                                 ${CMAKE_CURRENT_BINARY_DIR}/e2e_config)
set_tests_properties(e2e_config PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
# Keys that always work, a layout that survives resizes, exports that never overwrite (tests/e2e_window_ux.sh).
add_test(NAME e2e_window_ux COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_window_ux.sh $<TARGET_FILE:snakesim>
                                    ${CMAKE_CURRENT_BINARY_DIR}/e2e_window_ux)
set_tests_properties(e2e_window_ux PROPERTIES TIMEOUT 120 RUN_SERIAL TRUE)
# The timeline: scrub back and resume equals the headless run; `replay` opens an exported trace
# (tests/e2e_window_timeline.sh).
add_test(NAME e2e_window_timeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_window_timeline.sh $<TARGET_FILE:snakesim>
                                          ${CMAKE_CURRENT_BINARY_DIR}/e2e_window_timeline)
set_tests_properties(e2e_window_timeline PROPERTIES TIMEOUT 180 RUN_SERIAL TRUE)
# Issue 25's live session: the record in the cache folder under its cap, a resume that never blocks a frame,
# quick key presses, quitting and SIGTERM (tests/e2e_window_live.sh).
add_test(NAME e2e_window_live COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_window_live.sh $<TARGET_FILE:snakesim>
                                      ${CMAKE_CURRENT_BINARY_DIR}/e2e_window_live)
set_tests_properties(e2e_window_live PROPERTIES TIMEOUT 300 RUN_SERIAL TRUE)
# `snakesim reproduce --quick`: the report's sections, figures and CSVs (tests/e2e_reproduce.sh).
add_test(NAME e2e_reproduce COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/e2e_reproduce.sh $<TARGET_FILE:snakesim>
                                    ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_reproduce)
set_tests_properties(e2e_reproduce PROPERTIES TIMEOUT 400)
# Slurm (issue 15): munged, slurmctld and slurmd on localhost, an atlas as a 4-task job array and its merge
# through examples/slurm/, compared with the unsharded atlas (tests/slurm/test_slurm.sh; skipped without the
# binaries or root).
add_test(NAME slurm_atlas COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm/test_slurm.sh $<TARGET_FILE:snakesim>
                                  ${PROJECT_SOURCE_DIR})
set_tests_properties(slurm_atlas PROPERTIES TIMEOUT 400 LABELS slurm SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
# The Python module (tests/python, pytest; python/CMakeLists.txt): one ctest test per file, run by the
# module's interpreter on the build tree's package, with the `snakesim` executable to compare against.
if(SNAKESIM_PYTHON)
  execute_process(COMMAND ${SNAKESIM_PYTHON_EXECUTABLE} -c "import pytest" RESULT_VARIABLE snakesim_pytest_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT snakesim_pytest_rc EQUAL 0)
    if(SNAKESIM_TESTS STREQUAL "AUTO")
      message(STATUS "snakesim: the Python tests are left out: pytest is missing for ${SNAKESIM_PYTHON_EXECUTABLE} "
                     "(apt-get install python3-pytest, or bash scripts/setup.sh)")
    else()
      message(FATAL_ERROR "snakesim's Python tests need pytest for ${SNAKESIM_PYTHON_EXECUTABLE}: install the Debian "
                          "package 'python3-pytest' (or configure with -DSNAKESIM_PYTHON=OFF)")
    endif()
  endif()
  if(NOT snakesim_pytest_rc EQUAL 0)
    set(SNAKESIM_PY_TESTS)
  else()
    file(GLOB SNAKESIM_PY_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  endif()
  foreach(f ${SNAKESIM_PY_TESTS})
    get_filename_component(name ${f} NAME_WE)
    add_test(NAME python_${name} COMMAND ${SNAKESIM_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider ${f})
    set_tests_properties(python_${name} PROPERTIES TIMEOUT 300
      ENVIRONMENT "PYTHONPATH=${SNAKESIM_PYTHON_DIR};SNAKESIM_EXE=$<TARGET_FILE:snakesim>;MPLBACKEND=Agg")
  endforeach()
  # `snakesim bench --quick` then measures py_step_us too (tests/cli/test_bench.cpp): the module is built first;
  # tests/cli/test_tune.cpp runs it through the same interpreter.
  target_compile_definitions(snakesim_cli_tests PRIVATE SNAKESIM_PYTHON_BUILT=1
                             SNAKESIM_PYTHON_DIR="${SNAKESIM_PYTHON_DIR}" SNAKESIM_PYTHON_EXE="${SNAKESIM_PYTHON_EXECUTABLE}")
  add_dependencies(snakesim_cli_tests snakesim_python)
endif()
# No heap traffic in the per-step path (tests/alloc/): a binary of its own, because it replaces malloc with
# a counting wrapper. Not under the sanitizers, which replace malloc themselves.
if(NOT SNAKESIM_SANITIZE)
  add_executable(snakesim_alloc_tests ${CMAKE_CURRENT_SOURCE_DIR}/alloc/test_no_heap_per_step.cpp)
  target_link_libraries(snakesim_alloc_tests PRIVATE snakesim_sim GTest::gtest_main)
  target_compile_options(snakesim_alloc_tests PRIVATE ${SNAKESIM_WARNINGS})
  gtest_discover_tests(snakesim_alloc_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endif()
# The documentation (docs/contributing.md): the site builds with `mkdocs build --strict`; the generated pages
# (docs/cli/, docs/python-api.md) and the Python stubs match what the program says now; a sample of
# docs/reproduction reruns to the same numbers; the Debian package builds, installs into a temporary root and
# runs from outside the checkout.
add_test(NAME docs_site COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_docs_site.sh ${PROJECT_SOURCE_DIR}
                                ${CMAKE_BINARY_DIR}/site)
set_tests_properties(docs_site PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77 LABELS docs)
if(NOT SNAKESIM_PYTHON_EXECUTABLE_OR_PYTHON3)
  message(FATAL_ERROR "snakesim's docs tests need python3: install the Debian package 'python3'")
endif()
if(SNAKESIM_PYTHON)
  set(snakesim_gen_docs_python --python-dir ${SNAKESIM_PYTHON_DIR})
endif()
add_test(NAME docs_generated COMMAND ${SNAKESIM_PYTHON_EXECUTABLE_OR_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/gen_docs.py
                                     --exe $<TARGET_FILE:snakesim> ${snakesim_gen_docs_python} --check)
set_tests_properties(docs_generated PROPERTIES TIMEOUT 120 LABELS docs)
add_test(NAME reproduction_sample COMMAND ${SNAKESIM_PYTHON_EXECUTABLE_OR_PYTHON3}
                                          ${PROJECT_SOURCE_DIR}/scripts/reproduction.py sample
                                          --exe $<TARGET_FILE:snakesim> --work ${CMAKE_CURRENT_BINARY_DIR}/reproduction_sample)
set_tests_properties(reproduction_sample PROPERTIES TIMEOUT 300 LABELS docs)
if(SNAKESIM_PYTHON)
  add_test(NAME package_deb COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/package/test_deb.sh ${CMAKE_BINARY_DIR}
                                    ${SNAKESIM_PYTHON_EXECUTABLE})
  set_tests_properties(package_deb PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77 LABELS package)
endif()
set(SNAKESIM_TESTS ON PARENT_SCOPE)
