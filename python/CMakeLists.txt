# The Python module: build/.../python/quatray/ is the package (its .py files and the
# C++ extension _quatray), importable with PYTHONPATH=build/release/python.
# NO_EXTRAS: no link-time optimisation (the module is glue; its link stays quick).
pybind11_add_module(quatray_python MODULE NO_EXTRAS src/module.cpp src/released_call.cpp
  src/arrays.cpp src/scene_handle.cpp)
target_link_libraries(quatray_python PRIVATE quatray_app)
target_include_directories(quatray_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
set(QUATRAY_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/quatray)
set_target_properties(quatray_python PROPERTIES OUTPUT_NAME _quatray
  LIBRARY_OUTPUT_DIRECTORY ${QUATRAY_PYTHON_PACKAGE})

# The package's Python files, copied beside the extension at every build.
file(GLOB python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/quatray/*.py)
set(copied_python_files)
foreach(file IN LISTS python_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${QUATRAY_PYTHON_PACKAGE}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${QUATRAY_PYTHON_PACKAGE}/${name}
    DEPENDS ${file})
  list(APPEND copied_python_files ${QUATRAY_PYTHON_PACKAGE}/${name})
endforeach()
add_custom_target(quatray_python_files ALL DEPENDS ${copied_python_files})
add_dependencies(quatray_python quatray_python_files)

if(BUILD_TESTING)
  execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy"
                  RESULT_VARIABLE python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(python_test_modules EQUAL 0)
    file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
    foreach(test IN LISTS python_tests)
      get_filename_component(name ${test} NAME_WE)
      add_test(NAME python.${name}
               COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(python.${name} PROPERTIES LABELS python
        ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};QUATRAY_BINARY=$<TARGET_FILE:quatray>;QUATRAY_SOURCE_DIR=${PROJECT_SOURCE_DIR};QUATRAY_BUILD_DIR=${PROJECT_BINARY_DIR};CMAKE_COMMAND=${CMAKE_COMMAND};MPLBACKEND=Agg")
    endforeach()
  else()
    message(STATUS "Python module: its tests need python3-pytest and python3-numpy")
  endif()
endif()

# Installed into the folder Debian's python3 reads packages from under the prefix:
# lib/python3/dist-packages for /usr (where Debian's packages, and so the .deb, put
# them), lib/python3.X/dist-packages under any other (on sys.path for /usr/local; for
# another prefix, PYTHONPATH names it). Chosen when installing: --prefix may differ from
# the prefix configured.
install(CODE "
  if(CMAKE_INSTALL_PREFIX STREQUAL \"/usr\")
    set(quatray_site lib/python3/dist-packages)
  else()
    set(quatray_site lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
  endif()
  file(INSTALL DESTINATION \"\${CMAKE_INSTALL_PREFIX}/\${quatray_site}\" TYPE DIRECTORY
       FILES \"${QUATRAY_PYTHON_PACKAGE}\" PATTERN __pycache__ EXCLUDE)
")
