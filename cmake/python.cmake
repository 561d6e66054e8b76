# The Python module (python/), built when Debian's pybind11 is found for Debian's
# python3 (pybind11-dev, python3-dev). That interpreter is named explicitly: the first
# python3 on PATH may be another one (pyenv's, a virtualenv's) without Debian's NumPy,
# for which a module built here would not import. QUATRAY_PYTHON=OFF skips it.
option(QUATRAY_PYTHON "Build the Python module when pybind11 is found" ON)
set(QUATRAY_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "The Python interpreter the module is built for and its tests run with")
set(QUATRAY_PYTHON_MODULE OFF)
if(NOT QUATRAY_PYTHON)
  message(STATUS "Python module: not built (QUATRAY_PYTHON is OFF)")
elseif(QUATRAY_SANITIZE OR QUATRAY_FUZZ)
  # A sanitized module would need the sanitizer runtime preloaded into the interpreter.
  message(STATUS "Python module: not built in a sanitizer or fuzzing build")
else()
  set(Python_EXECUTABLE ${QUATRAY_PYTHON_EXECUTABLE})
  find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(NOT Python_FOUND)
    message(STATUS "Python module: not built: no Python headers for ${QUATRAY_PYTHON_EXECUTABLE} "
                   "(apt-get install python3-dev, or set QUATRAY_PYTHON_EXECUTABLE)")
  elseif(NOT pybind11_FOUND)
    message(STATUS "Python module: not built: pybind11 not found (apt-get install pybind11-dev)")
  else()
    set(QUATRAY_PYTHON_MODULE ON)
    # The stage libraries are static and go into the module, a shared object, too. No
    # semantic interposition: calls within them stay direct, as in the program.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    add_compile_options(-fno-semantic-interposition)
    message(STATUS "Python module: building for ${Python_EXECUTABLE} (Python ${Python_VERSION}, "
                   "pybind11 ${pybind11_VERSION})")
  endif()
endif()
