# The Python module `snakesim` (Debian: python3-pybind11 / pybind11-dev, python3-numpy, python3-dev): the C++
# half `_snakesim` (snakesim_py.cpp on the Session, batch/ and io/) and the pure-Python package
# (snakesim/*.py) are put together in ${CMAKE_BINARY_DIR}/python/snakesim, so that PYTHONPATH=build/python
# imports it from the build tree; `cmake --install` copies the package, with the scenario files, into the
# interpreter's dist-packages.
#
# The interpreter: SNAKESIM_PYTHON_EXECUTABLE, by default Debian's /usr/bin/python3 (the one that Debian's
# numpy and pybind11 are for; a python3 earlier on PATH, e.g. pyenv's, usually has neither).
if(EXISTS /usr/bin/python3)
  set(snakesim_default_python /usr/bin/python3)
else()
  find_program(snakesim_default_python NAMES python3)
endif()
set(SNAKESIM_PYTHON_EXECUTABLE ${snakesim_default_python} CACHE FILEPATH "The Python interpreter of the snakesim module")
if(NOT SNAKESIM_PYTHON_EXECUTABLE OR NOT EXISTS ${SNAKESIM_PYTHON_EXECUTABLE})
  message(FATAL_ERROR "snakesim's Python module needs python3: install the Debian package 'python3-dev' "
                      "(or configure with -DSNAKESIM_PYTHON=OFF)")
endif()
execute_process(COMMAND ${SNAKESIM_PYTHON_EXECUTABLE} -c "import numpy" RESULT_VARIABLE snakesim_numpy_rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT snakesim_numpy_rc EQUAL 0)
  message(FATAL_ERROR "snakesim's Python module needs numpy for ${SNAKESIM_PYTHON_EXECUTABLE}: install the Debian "
                      "package 'python3-numpy' (or configure with -DSNAKESIM_PYTHON=OFF)")
endif()
set(Python_EXECUTABLE ${SNAKESIM_PYTHON_EXECUTABLE})
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_Development.Module_FOUND)
  message(FATAL_ERROR "snakesim's Python module needs the headers of ${SNAKESIM_PYTHON_EXECUTABLE}: install the "
                      "Debian package 'python3-dev'")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "snakesim's Python module needs pybind11: install the Debian packages 'pybind11-dev' and "
                      "'python3-pybind11'")
endif()
set(SNAKESIM_PYTHON_VERSION "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
set(SNAKESIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(SNAKESIM_PYTHON_EXECUTABLE ${SNAKESIM_PYTHON_EXECUTABLE} PARENT_SCOPE)

# The libraries go into a shared object: position-independent code.
set_target_properties(snakesim_sim snakesim_io snakesim_session snakesim_batch PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(snakesim_python MODULE snakesim_py.cpp py_batch.cpp py_tune.cpp py_simulation_bind.cpp
                    py_simulation.cpp json_py.cpp)
set_target_properties(snakesim_python PROPERTIES OUTPUT_NAME _snakesim
                                                 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/snakesim)
target_link_libraries(snakesim_python PRIVATE snakesim_batch snakesim_session snakesim_io snakesim_sim)
target_compile_options(snakesim_python PRIVATE ${SNAKESIM_WARNINGS})

# The pure-Python files, copied next to the C++ module (again whenever one changes: configure_file).
file(GLOB SNAKESIM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/snakesim/*.py)
set(snakesim_py_built)
foreach(f ${SNAKESIM_PY_SOURCES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CMAKE_BINARY_DIR}/python/snakesim/${name} COPYONLY)
  list(APPEND snakesim_py_built ${CMAKE_BINARY_DIR}/python/snakesim/${name})
endforeach()
configure_file(snakesim/_build_info.py.in ${CMAKE_BINARY_DIR}/python/snakesim/_build_info.py @ONLY)
list(APPEND snakesim_py_built ${CMAKE_BINARY_DIR}/python/snakesim/_build_info.py)

# Installed into the interpreter's dist-packages (Debian; site-packages elsewhere) under the install prefix:
# lib/python3.X/dist-packages, which Debian's python3 searches under /usr/local (the default prefix) and /usr.
execute_process(COMMAND ${SNAKESIM_PYTHON_EXECUTABLE} -c "import sysconfig; print(sysconfig.get_path('platlib'))"
                OUTPUT_VARIABLE snakesim_platlib OUTPUT_STRIP_TRAILING_WHITESPACE)
get_filename_component(snakesim_site ${snakesim_platlib} NAME)
set(SNAKESIM_PYTHON_INSTALL_DIR "lib/python${SNAKESIM_PYTHON_VERSION}/${snakesim_site}"
    CACHE STRING "Where `cmake --install` puts the snakesim package, relative to the install prefix")
install(TARGETS snakesim_python LIBRARY DESTINATION ${SNAKESIM_PYTHON_INSTALL_DIR}/snakesim COMPONENT python)
install(FILES ${snakesim_py_built} DESTINATION ${SNAKESIM_PYTHON_INSTALL_DIR}/snakesim COMPONENT python)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/scenarios DESTINATION ${SNAKESIM_PYTHON_INSTALL_DIR}/snakesim/assets
        COMPONENT python)
