# The commands (every file here but main.cpp) form an object library that the seareq binary and the
# command-line fuzz target (tests/fuzz) both link, so a build with both compiles them once. An object library,
# not a static one: each command registers itself from a static initializer that nothing references by name,
# which a linker would drop from an archive.
file(GLOB app_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(FILTER app_sources EXCLUDE REGEX "/main\\.cpp$")
add_library(seareq_commands OBJECT ${app_sources})
target_include_directories(seareq_commands PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(seareq_commands PUBLIC seareq::report CLI11::CLI11)
# Only the files that print them (or key the check's stage cache with them) see the version and revision, so a
# new revision recompiles three files, not every command.
set_source_files_properties(cli.cpp cmd_run.cpp cmd_check.cpp PROPERTIES COMPILE_DEFINITIONS
                            "SEAREQ_VERSION=\"${PROJECT_VERSION}\";SEAREQ_GIT_REVISION=\"${seareq_git_revision}\"")
seareq_warnings(seareq_commands)

add_executable(seareq main.cpp)
target_link_libraries(seareq PRIVATE seareq_commands)
seareq_warnings(seareq)
set_target_properties(seareq PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")
