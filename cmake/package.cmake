# Installation and the Debian package (CPack DEB).
#
#   cmake --install build [--prefix P]   the executable, the assets, the .desktop entry and the icon under P
#                                        (default /usr/local), and the Python module into
#                                        P/lib/python3.X/dist-packages (component python)
#   cmake --build build --target package  build/snakesim_VERSION_amd64.deb: the same for prefix /usr, with the
#                                        Python module where Debian's python3 looks (/usr/lib/python3/
#                                        dist-packages), a man page made by help2man from `snakesim --help`,
#                                        and the Debian runtime packages it needs as dependencies
#
# The executable finds its assets at PREFIX/share/snakesim/assets (io/assets.cpp), the Python module at the
# same place relative to its own directory (python/snakesim/__init__.py), so an installed tree never reads
# the checkout. tests/package/test_deb.sh installs the .deb into a temporary root with dpkg -x and runs it.
install(TARGETS snakesim RUNTIME DESTINATION bin COMPONENT runtime)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION share/snakesim/assets COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/snakesim.desktop DESTINATION share/applications COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/snakesim.svg DESTINATION share/icons/hicolor/scalable/apps
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/packaging/snakesim.png DESTINATION share/icons/hicolor/256x256/apps
        COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/CHANGELOG.md ${PROJECT_SOURCE_DIR}/README.md DESTINATION share/doc/snakesim
        COMPONENT runtime)

# Only in the package (EXCLUDE_FROM_ALL: `cmake --install` leaves them out): the man page, and the Python
# module for Debian's python3 (/usr/lib/python3/dist-packages; `cmake --install` puts it into
# lib/python3.X/dist-packages, which Debian's python3 searches under /usr/local).
find_program(SNAKESIM_HELP2MAN help2man)
install(CODE "
  if(NOT EXISTS \"${SNAKESIM_HELP2MAN}\")
    message(FATAL_ERROR \"the man page needs help2man: install the Debian package 'help2man' (apt-get install help2man)\")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:snakesim> -DHELP2MAN=${SNAKESIM_HELP2MAN}
                          -DOUT=${CMAKE_BINARY_DIR}/man/snakesim.1 -P ${PROJECT_SOURCE_DIR}/cmake/manpage.cmake
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR \"help2man failed (\${rc})\")
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/share/man/man1\" TYPE FILE FILES ${CMAKE_BINARY_DIR}/man/snakesim.1.gz)
  " COMPONENT deb EXCLUDE_FROM_ALL)
if(SNAKESIM_PYTHON)
  install(TARGETS snakesim_python LIBRARY DESTINATION lib/python3/dist-packages/snakesim COMPONENT deb
          EXCLUDE_FROM_ALL)
  install(FILES ${SNAKESIM_PYTHON_FILES} DESTINATION lib/python3/dist-packages/snakesim COMPONENT deb
          EXCLUDE_FROM_ALL)
endif()

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME snakesim)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "snakesim maintainers <snakesim@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "planar snake robot simulator: head-trajectory tracking under joint failures")
set(CPACK_PACKAGE_DESCRIPTION
    "snakesim simulates a planar snake robot (Box2D, or the analytic model integrated with RK4) tracking a
head trajectory with the cost-descent controller of Ariizumi et al., with an EKF, joint failures, an
interactive window, batch studies (sweeps, failure atlases, the paper's reproduction), figures, videos and a
Python module.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # snakesim_VERSION_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)  # the shared libraries' packages, found by dpkg-shlibdeps
if(SNAKESIM_PYTHON)
  set(CPACK_DEBIAN_PACKAGE_DEPENDS
      "python3 (>= ${SNAKESIM_PYTHON_VERSION}), python3 (<< ${SNAKESIM_PYTHON_VERSION_NEXT}), python3-numpy")
endif()
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "ffmpeg, python3-h5py, python3-pandas, python3-matplotlib")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "slurm-client")
# One package from the runtime and deb components (the Python module for Debian's python3 and the man page);
# the component python is `cmake --install`'s.
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_GROUPING ALL_COMPONENTS_IN_ONE)
set(CPACK_COMPONENTS_ALL runtime deb)
set(CPACK_STRIP_FILES ON)
include(CPack)
