# `cmake --install BUILD --prefix P` and `cpack -G DEB`: quatray as installed software.
#   P/bin/quatray, P/bin/quatray-farm
#   P/lib/quatray/libquatray_oiio.so       the OpenImageIO module (found from ../lib/quatray)
#   P/share/quatray/scenes/                 example and lecture scenes, with their models
#   P/share/quatray/slurm/                  the farm's sbatch files and local test cluster
#   P/share/doc/quatray/                    README, LICENSE, docs/
#   P/share/man/man1/quatray.1              from the program's own --help texts
#   P/share/bash-completion/completions/quatray
#   P/lib/python3/dist-packages/quatray/  the Python module, when built (python/CMakeLists.txt;
#                                         lib/python3.X/dist-packages under another prefix)
include(GNUInstallDirs)

install(TARGETS quatray RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(NOT QUATRAY_SANITIZE AND NOT QUATRAY_FUZZ)
  install(TARGETS quatray_oiio LIBRARY DESTINATION lib/quatray)
endif()
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/quatray/scenes)
install(PROGRAMS contrib/slurm/quatray-farm DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS contrib/slurm/render-shard.sbatch contrib/slurm/assemble.sbatch
                 contrib/slurm/local-cluster.sh
        DESTINATION ${CMAKE_INSTALL_DATADIR}/quatray/slurm)
install(FILES README.md LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES contrib/bash-completion/quatray
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)

set(QUATRAY_MANPAGE ${CMAKE_BINARY_DIR}/quatray.1)
add_custom_command(OUTPUT ${QUATRAY_MANPAGE}
  COMMAND ${CMAKE_COMMAND} -DQUATRAY=$<TARGET_FILE:quatray> -DOUT=${QUATRAY_MANPAGE}
          -DVERSION=${PROJECT_VERSION} -P ${PROJECT_SOURCE_DIR}/cmake/manpage.cmake
  DEPENDS quatray ${PROJECT_SOURCE_DIR}/cmake/manpage.cmake
  COMMENT "Writing the man page quatray.1 from quatray's --help")
add_custom_target(quatray_manpage ALL DEPENDS ${QUATRAY_MANPAGE})
install(FILES ${QUATRAY_MANPAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)

# The .deb: its Depends come from dpkg-shlibdeps on what is installed (the program and
# the module; libcpp-httplib0.11, serve's HTTP server, comes this way), plus the fonts
# the labels need at run time and what the farm scripts call.
set(CPACK_PACKAGE_NAME quatray)
set(CPACK_PACKAGE_VENDOR "the quatray developers")
set(CPACK_PACKAGE_CONTACT "quatray developers <quatray@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_DESCRIPTION "A CPU ray tracer for pictures and animations of 3D rotations
done with quaternions: scenes of instanced objects whose orientations are quaternions
composed through a parent/child hierarchy, traced with Embree, written with OpenImageIO.")
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # quatray_<version>_amd64.deb
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "fonts-dejavu-core, fonts-dejavu-extra")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "ffmpeg, slurm-client")
if(QUATRAY_PYTHON_MODULE)
  # The module in /usr/lib/python3/dist-packages (python/CMakeLists.txt), built for one
  # minor version of Python's ABI.
  math(EXPR python_next_minor "${Python_VERSION_MINOR} + 1")
  set(python_built "${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}")
  set(python_next "${Python_VERSION_MAJOR}.${python_next_minor}")
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS
      "python3 (>= ${python_built}), python3 (<< ${python_next}), python3-numpy")
endif()
set(CPACK_STRIP_FILES ON)
include(CPack)
