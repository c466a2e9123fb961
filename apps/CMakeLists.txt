file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(seareq ${app_sources})
target_link_libraries(seareq PRIVATE seareq::report CLI11::CLI11)
target_compile_definitions(seareq PRIVATE SEAREQ_VERSION="${PROJECT_VERSION}")
seareq_warnings(seareq)
set_target_properties(seareq PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

# The source revision for manifest.json, taken at configure time ("unknown" outside a git checkout).
execute_process(COMMAND git rev-parse --short=12 HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE seareq_git_revision OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                RESULT_VARIABLE seareq_git_result)
if(NOT seareq_git_result EQUAL 0 OR seareq_git_revision STREQUAL "")
  set(seareq_git_revision "unknown")
endif()
target_compile_definitions(seareq PRIVATE SEAREQ_GIT_REVISION="${seareq_git_revision}")
