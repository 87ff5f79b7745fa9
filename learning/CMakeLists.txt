# learning: networks, coarse coding, replay store, the three stage trainers, plan
# activation and motor-program selection (paper §2.3, Appendix Algorithms 1–3).
# Eigen, zlib (the model file's CRC-32) and the standard library only: no physics. Sources
# listed explicitly.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(ZLIB REQUIRED)

add_library(causact_learning
  cascade.cpp
  causative_trainer.cpp
  coarse_code.cpp
  location_probe.cpp
  mlp.cpp
  model_file.cpp
  motor_programs.cpp
  plan_activation.cpp
  reach_trainer.cpp
  replay_store.cpp
  replay_training.cpp
  simple_trainer.cpp
  stage.cpp
  trial_record.cpp
)
add_library(causact::learning ALIAS causact_learning)
target_include_directories(causact_learning PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(causact_learning PUBLIC Eigen3::Eigen PRIVATE ZLIB::ZLIB causact_warnings)
