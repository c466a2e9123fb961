file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(seareq ${app_sources})
target_link_libraries(seareq PRIVATE seareq::report CLI11::CLI11)
target_compile_definitions(seareq PRIVATE SEAREQ_VERSION="${PROJECT_VERSION}"
                                          SEAREQ_GIT_REVISION="${seareq_git_revision}")  # set at the top
seareq_warnings(seareq)
set_target_properties(seareq PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
