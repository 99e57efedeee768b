# The Python module `snakesim` (Debian: python3-pybind11 / pybind11-dev, python3-numpy, python3-dev): the C++
# half `_snakesim` (snakesim_py.cpp on the Session, batch/ and io/) and the pure-Python package
# (snakesim/*.py) are put together in ${CMAKE_BINARY_DIR}/python/snakesim, so that PYTHONPATH=build/python
# imports it from the build tree; `cmake --install` copies the package, with the scenario files, into the
# interpreter's dist-packages.
#
# Each missing package stops the configure when SNAKESIM_PYTHON is ON and leaves the module out, with a note
# naming the package, when it is AUTO (the top-level CMakeLists.txt).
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
  snakesim_optional_missing(SNAKESIM_PYTHON "python3 (SNAKESIM_PYTHON_EXECUTABLE)" python3-dev)
endif()
execute_process(COMMAND ${SNAKESIM_PYTHON_EXECUTABLE} -c "import numpy" RESULT_VARIABLE snakesim_numpy_rc
                OUTPUT_QUIET ERROR_QUIET)
if(NOT snakesim_numpy_rc EQUAL 0)
  snakesim_optional_missing(SNAKESIM_PYTHON "numpy for ${SNAKESIM_PYTHON_EXECUTABLE}" python3-numpy)
endif()
set(Python_EXECUTABLE ${SNAKESIM_PYTHON_EXECUTABLE})
find_package(Python COMPONENTS Interpreter Development.Module QUIET)
if(NOT Python_Development.Module_FOUND)
  snakesim_optional_missing(SNAKESIM_PYTHON "the headers of ${SNAKESIM_PYTHON_EXECUTABLE}" python3-dev)
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  snakesim_optional_missing(SNAKESIM_PYTHON "pybind11" "pybind11-dev python3-pybind11")
endif()
set(SNAKESIM_PYTHON ON PARENT_SCOPE)  # AUTO found everything
set(SNAKESIM_PYTHON_VERSION "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
set(SNAKESIM_PYTHON_VERSION ${SNAKESIM_PYTHON_VERSION} PARENT_SCOPE)
set(SNAKESIM_PYTHON_DIR ${CMAKE_BINARY_DIR}/python PARENT_SCOPE)
set(SNAKESIM_PYTHON_EXECUTABLE ${SNAKESIM_PYTHON_EXECUTABLE} PARENT_SCOPE)

# The libraries go into a shared object: position-independent code.
set_target_properties(snakesim_sim snakesim_io snakesim_session snakesim_batch PROPERTIES POSITION_INDEPENDENT_CODE ON)

pybind11_add_module(snakesim_python MODULE snakesim_py.cpp py_simulation.cpp json_py.cpp)
set_target_properties(snakesim_python PROPERTIES OUTPUT_NAME _snakesim
                                                 LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/snakesim)
target_link_libraries(snakesim_python PRIVATE snakesim_batch snakesim_session snakesim_io snakesim_sim)
target_compile_options(snakesim_python PRIVATE ${SNAKESIM_WARNINGS})

# The pure-Python files, copied next to the C++ module (again whenever one changes: configure_file).
# With them the typing marker py.typed and the stubs of the C++ half (_snakesim.pyi, scripts/gen_docs.py).
file(GLOB SNAKESIM_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/snakesim/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/snakesim/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/snakesim/py.typed)
set(snakesim_py_built)
foreach(f ${SNAKESIM_PY_SOURCES})
  get_filename_component(name ${f} NAME)
  configure_file(${f} ${CMAKE_BINARY_DIR}/python/snakesim/${name} COPYONLY)
  list(APPEND snakesim_py_built ${CMAKE_BINARY_DIR}/python/snakesim/${name})
endforeach()
configure_file(snakesim/_build_info.py.in ${CMAKE_BINARY_DIR}/python/snakesim/_build_info.py @ONLY)
list(APPEND snakesim_py_built ${CMAKE_BINARY_DIR}/python/snakesim/_build_info.py)
set(SNAKESIM_PYTHON_FILES ${snakesim_py_built} PARENT_SCOPE)  # the .deb's copy (cmake/package.cmake)
math(EXPR snakesim_python_minor_next "${Python_VERSION_MINOR} + 1")
set(SNAKESIM_PYTHON_VERSION_NEXT "${Python_VERSION_MAJOR}.${snakesim_python_minor_next}" PARENT_SCOPE)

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
