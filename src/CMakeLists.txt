seareq_layer(core     DEPS Eigen3::Eigen)
seareq_layer(ode      DEPS seareq::core Boost::headers)
seareq_layer(sampling DEPS seareq::core Boost::headers TBB::tbb)
seareq_layer(slip     DEPS seareq::ode)
seareq_layer(leg      DEPS seareq::core Boost::headers)
seareq_layer(control  DEPS seareq::leg)
seareq_layer(actuator DEPS seareq::core)
seareq_layer(sim      DEPS seareq::slip seareq::control seareq::actuator)
# The trial kernels are files of their own in a unity build too. Batched, the ideal, SEA and actuated closed loops
# share one translation unit: GCC then sees several callers of the controller and chain-term templates and stops
# inlining them into the SEA leg's derivative (callgrind, the SEA trials of the N = 300 study: 14.14 G
# instructions batched against 12.99 G as single files, +8.8 %; the same results). bench/README.md, issue 16.
set_source_files_properties(sim/actuated_trial.cpp sim/leg_trial.cpp sim/sea_trial.cpp
                            PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
seareq_layer(study    DEPS seareq::sampling seareq::sim TBB::tbb)
if(SEAREQ_MPI)
  target_link_libraries(seareq_study PUBLIC MPI::MPI_CXX)
  target_compile_definitions(seareq_study PRIVATE SEAREQ_HAVE_MPI=1)
endif()
seareq_layer(io       DEPS seareq::study tomlplusplus::tomlplusplus nlohmann_json::nlohmann_json
                           urdfdom::urdfdom_model SQLite::SQLite3)
seareq_layer(report   DEPS seareq::io)
