# The world assembly and (later) the closed loop: PID, CVODE, trial runner.

add_library(causact_control
  scripted_arm_drive.cpp
  world.cpp
)
target_include_directories(causact_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_control PUBLIC causact_biomech causact_objects causact_simbody PRIVATE causact_warnings)
