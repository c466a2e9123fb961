include(GoogleTest)
# One executable per layer; drop a tests/<layer>/<name>_test.cpp and it is picked up.
seareq_tests(sampling DEPS seareq::sampling)
seareq_tests(slip     DEPS seareq::slip)
seareq_tests(ode      DEPS seareq::ode)
seareq_tests(leg      DEPS seareq::leg)
seareq_tests(control  DEPS seareq::control)
seareq_tests(actuator DEPS seareq::actuator seareq::ode)
seareq_tests(sim      DEPS seareq::sim)
seareq_tests(study    DEPS seareq::study)
seareq_tests(io       DEPS seareq::io)
seareq_tests(report   DEPS seareq::report)
seareq_tests(apps     DEPS nlohmann_json::nlohmann_json)
if(SEAREQ_MPI)  # launcher_cli_test.cpp: what a build with MPI says to processes MPI did not join
  target_compile_definitions(seareq_apps_tests PRIVATE SEAREQ_TEST_MPI=1)
endif()

# No file a user reads names the private specification (README.md, docs/, examples/, apps/); the second test
# runs the same check on a tree with a planted reference and must fail, so the check is known to bite.
add_test(NAME docs.no_private_references
         COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/no_private_references.cmake)
add_test(NAME docs.no_private_references_detects_a_planted_one
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/data/private_reference
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/docs/no_private_references.cmake)
set_tests_properties(docs.no_private_references_detects_a_planted_one PROPERTIES
                     PASS_REGULAR_EXPRESSION "docs/planted.md:1: names 'design.md'")

# MuJoCo is a test oracle only (tests/mujoco/), built when the library is found (Debian: libmujoco-dev). Its
# Debian CMake config names an include directory the package does not ship (/usr/include/libqhull_r), which
# makes any target linking mujoco::mujoco fail to generate, so the header and the library are found directly.
find_path(SEAREQ_MUJOCO_INCLUDE_DIR mujoco/mujoco.h)
find_library(SEAREQ_MUJOCO_LIBRARY mujoco)
if(SEAREQ_MUJOCO_INCLUDE_DIR AND SEAREQ_MUJOCO_LIBRARY)
  add_library(seareq_mujoco_oracle INTERFACE)
  target_include_directories(seareq_mujoco_oracle SYSTEM INTERFACE "${SEAREQ_MUJOCO_INCLUDE_DIR}")
  target_link_libraries(seareq_mujoco_oracle INTERFACE "${SEAREQ_MUJOCO_LIBRARY}")
  seareq_tests(mujoco DEPS seareq::io seareq_mujoco_oracle)
  # As one batch, GCC 12 inlines Eigen deeply enough to warn (-Warray-bounds) inside emmintrin.h, wrongly.
  set_target_properties(seareq_mujoco_tests PROPERTIES UNITY_BUILD OFF)
else()
  message(STATUS "MuJoCo not found: the MuJoCo oracle tests (tests/mujoco) are not built")
endif()

# mpirun -n 1, 2, 3 (issue 16 item 1), oversubscribed so that any machine runs them; OpenMPI refuses root
# (CI runs as root) unless told. ranks_test.sh says what each case checks.
if(SEAREQ_MPI)
  find_program(SEAREQ_MPIRUN NAMES mpirun mpiexec REQUIRED)
  foreach(case files error dies resume alone keys legs signal)
    add_test(NAME mpi.${case}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/ranks_test.sh $<TARGET_FILE:seareq> ${PROJECT_SOURCE_DIR}/examples
                     ${CMAKE_CURRENT_BINARY_DIR}/mpi-${case} ${case})
    set_tests_properties(mpi.${case} PROPERTIES TIMEOUT 600
                         ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
  endforeach()
endif()

# seareq run --resume (issue 16 item 2): kills, signals and refusals; resume_test.sh says what each case checks.
# Under the sanitizers (the asan preset) it runs a smaller study: SEAREQ_TEST_SANITIZED.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(seareq_sanitized_env "SEAREQ_TEST_SANITIZED=1")
else()
  set(seareq_sanitized_env "")
endif()
foreach(case kill9 signals resumed full refused keys legs replaced)
  add_test(NAME resume.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/apps/resume_test.sh $<TARGET_FILE:seareq> ${PROJECT_SOURCE_DIR}/examples
                   ${CMAKE_CURRENT_BINARY_DIR}/resume-${case} ${case})
  set_tests_properties(resume.${case} PROPERTIES TIMEOUT 600 ENVIRONMENT "${seareq_sanitized_env}")
endforeach()
