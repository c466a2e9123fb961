# The Python package's tests (pytest, Debian python3-pytest), one ctest per file, run by the interpreter the
# module was built for, on the build tree's package (PYTHONPATH) and the built command line (SEAREQ_BINARY),
# whose output they compare with; test_install.py runs `cmake --install` of this build (SEAREQ_BUILD_DIR).
file(GLOB test_files CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/test_*.py")
foreach(file IN LISTS test_files)
  get_filename_component(name "${file}" NAME_WE)
  add_test(NAME python.${name}
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider "${file}"
           WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(python.${name} PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SEAREQ_BINARY=$<TARGET_FILE:seareq>;PYTHONDONTWRITEBYTECODE=1;SEAREQ_BUILD_DIR=${CMAKE_BINARY_DIR};SEAREQ_CMAKE=${CMAKE_COMMAND};SEAREQ_CACHE_DIR=${CMAKE_BINARY_DIR}/test-stage-cache/python.${name}"
                       TIMEOUT 300)
endforeach()
