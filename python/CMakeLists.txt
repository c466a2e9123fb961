# The Python package seareq: a thin pure-Python package (python/seareq/) over one private extension module,
# seareq._seareq (python/src/). The build tree's python/ directory is importable as it is:
#   PYTHONPATH=build/release/python /usr/bin/python3 -c "import seareq"
set(package_dir "${CMAKE_CURRENT_BINARY_DIR}/seareq")

pybind11_add_module(_seareq MODULE src/module.cpp src/config.cpp src/trial.cpp src/study.cpp
                                  src/check.cpp)
target_link_libraries(_seareq PRIVATE seareq::report)
target_compile_definitions(_seareq PRIVATE SEAREQ_VERSION="${PROJECT_VERSION}"
                                           SEAREQ_GIT_REVISION="${seareq_git_revision}")
seareq_warnings(_seareq)
set_target_properties(_seareq PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${package_dir}")

# The pure-Python files next to the module (configure_file re-runs when one changes).
file(GLOB package_files CONFIGURE_DEPENDS RELATIVE "${CMAKE_CURRENT_SOURCE_DIR}/seareq"
     "${CMAKE_CURRENT_SOURCE_DIR}/seareq/*.py" "${CMAKE_CURRENT_SOURCE_DIR}/seareq/*.pyi"
     "${CMAKE_CURRENT_SOURCE_DIR}/seareq/py.typed")
foreach(file IN LISTS package_files)
  configure_file("seareq/${file}" "${package_dir}/${file}" COPYONLY)
endforeach()

# cmake --install: into the interpreter's platform library directory under CMAKE_INSTALL_PREFIX
# (Debian: lib/python3.X/dist-packages, which /usr/local's python3 searches).
if(Python3_SITEARCH MATCHES "dist-packages")
  set(default_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages")
else()
  set(default_dir "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif()
set(SEAREQ_PYTHON_INSTALL_DIR "${default_dir}" CACHE STRING "Where cmake --install puts the seareq package")
install(TARGETS _seareq LIBRARY DESTINATION "${SEAREQ_PYTHON_INSTALL_DIR}/seareq" COMPONENT python)
list(TRANSFORM package_files PREPEND "${CMAKE_CURRENT_SOURCE_DIR}/seareq/")
install(FILES ${package_files} DESTINATION "${SEAREQ_PYTHON_INSTALL_DIR}/seareq" COMPONENT python)

if(SEAREQ_BUILD_TESTS)
  add_subdirectory("${PROJECT_SOURCE_DIR}/tests/python" "${CMAKE_BINARY_DIR}/tests/python")
endif()
