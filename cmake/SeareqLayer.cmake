# seareq_layer(NAME DEPS <targets...>)
# Declares the library target seareq_<NAME> for src/<NAME>: its sources are src/<NAME>/*.cpp, its public
# headers live in src/<NAME>/include/seareq/<NAME>/. Only the listed dependencies are visible to it, so an
# include from a layer below fails to compile instead of creeping in.
function(seareq_layer name)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  set(target seareq_${name})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp")
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/${name}/include")
    target_link_libraries(${target} PUBLIC ${ARG_DEPS})
    seareq_warnings(${target})
    if(SEAREQ_PYTHON_ENABLED)
      # Linked into the Python extension module (a shared object), so position-independent. -fPIC alone would
      # also keep calls between global functions interposable, which stops GCC inlining them; nothing here
      # relies on interposition, so the code is as an executable's (-fPIE, Debian's default) would be.
      set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
      target_compile_options(${target} PRIVATE -fno-semantic-interposition)
    endif()
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}/${name}/include")
    target_link_libraries(${target} INTERFACE ${ARG_DEPS})
  endif()
  add_library(seareq::${name} ALIAS ${target})
endfunction()

function(seareq_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
  if(SEAREQ_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  # The sanitizers' instrumentation makes GCC's -Wmaybe-uninitialized report false positives inside the
  # standard library (std::regex's std::function members, GCC 12); the release build keeps the warning.
  if(CMAKE_CXX_FLAGS MATCHES "-fsanitize" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
endfunction()

# seareq_tests(LAYER DEPS <targets...>): one GoogleTest executable per layer from tests/<LAYER>/*_test.cpp.
function(seareq_tests layer)
  cmake_parse_arguments(ARG "" "" "DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/*_test.cpp")
  if(NOT sources)
    return()
  endif()
  set(target seareq_${layer}_tests)
  add_executable(${target} ${sources} "${CMAKE_CURRENT_SOURCE_DIR}/support/cache_dir_per_test.cpp")
  target_include_directories(${target} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_link_libraries(${target} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${target} PRIVATE SEAREQ_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               SEAREQ_BINARY="$<TARGET_FILE:seareq>")
  if(layer STREQUAL "apps")
    add_dependencies(${target} seareq)  # tests of the command line run the built binary
  endif()
  seareq_warnings(${target})
  # `seareq check`'s stage cache in the build tree, not the user's home (io/stage_cache.hpp): one directory per
  # test (tests/support/cache_dir_per_test.cpp makes the subdirectory), so parallel ctest jobs never share one.
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 600
                                  ENVIRONMENT "SEAREQ_CACHE_DIR=${CMAKE_BINARY_DIR}/test-stage-cache/${target}")
endfunction()
