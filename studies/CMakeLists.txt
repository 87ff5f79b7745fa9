# studies: the causact command line (one *_command.cpp per subcommand), the evaluation
# protocol, model description and benchmarks.

add_library(causact_studies
  bench_command.cpp
  cli_errors.cpp
  cli_options.cpp
  curriculum_command.cpp
  describe_command.cpp
  dynamics_study.cpp
  evaluate_command.cpp
  failure_mechanism.cpp
  filmstrip_command.cpp
  failure_study.cpp
  learned_trial.cpp
  learned_vs_optimal.cpp
  learner_config_json.cpp
  locations.cpp
  map_command.cpp
  merge_command.cpp
  merged_runs.cpp
  model_description.cpp
  model_evaluation.cpp
  movement_metrics.cpp
  optimal_command.cpp
  output_files.cpp
  perturbation_map.cpp
  plot_command.cpp
  plot_scripts.cpp
  ${CMAKE_BINARY_DIR}/generated/causact/embedded_plot_scripts.cpp
  scene_command.cpp
  shell_quote.cpp
  trial_frame.cpp
  simulated_stage_world.cpp
  stage_checkpoint.cpp
  stage_training.cpp
  staged_directory.cpp
  statistics.cpp
  stop_request.cpp
  study_command.cpp
  study_rows.cpp
  sweep_command.cpp
  sweep_plan.cpp
  torque_share.cpp
  train_command.cpp
  training_bench.cpp
  trial_files.cpp
  trial_command.cpp
)
add_library(causact::studies ALIAS causact_studies)
target_include_directories(causact_studies PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(causact_studies
  PUBLIC causact::optimal causact::control causact::objects causact::retina causact::learning nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 causact_warnings)

find_package(Threads REQUIRED)
target_link_libraries(causact_studies PUBLIC Threads::Threads)
find_package(Boost 1.74 REQUIRED)
target_link_libraries(causact_studies PRIVATE Boost::headers)

add_executable(causact main.cpp)
target_link_libraries(causact PRIVATE causact::studies CLI11::CLI11 causact_warnings)

# Google Benchmark micro-benchmarks (run by hand; never part of the tests).
find_package(benchmark REQUIRED)
add_executable(causact_benchmarks benchmarks.cpp)
target_link_libraries(causact_benchmarks PRIVATE causact::studies benchmark::benchmark causact_warnings)
