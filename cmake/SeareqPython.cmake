# Finds what the Python module needs (SEAREQ_PYTHON: AUTO, ON or OFF) and sets SEAREQ_PYTHON_ENABLED.
#
# The interpreter is Debian's /usr/bin/python3 when there is one (the Debian packages python3-dev, -numpy,
# -pandas, -pybind11 are installed for it; a pyenv or virtualenv python3 first on PATH usually lacks them):
# pass -DPython3_EXECUTABLE=... to build for another.
if(SEAREQ_PYTHON STREQUAL "OFF")
  set(SEAREQ_PYTHON_ENABLED OFF)
  return()
endif()
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(Python3_FOUND AND pybind11_FOUND)
  set(SEAREQ_PYTHON_ENABLED ON)
  message(STATUS "seareq: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
elseif(SEAREQ_PYTHON STREQUAL "ON")
  message(FATAL_ERROR "SEAREQ_PYTHON=ON but Python 3 development files or pybind11 were not found "
                      "(Debian: python3-dev pybind11-dev)")
else()
  set(SEAREQ_PYTHON_ENABLED OFF)
  message(STATUS "seareq: no Python module (needs python3-dev and pybind11-dev)")
endif()
