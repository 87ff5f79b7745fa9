# The world assembly and (later) the closed loop: PID, CVODE, trial runner.

add_library(causact_control
  cvode_integrator.cpp
  feedforward.cpp
  hand_contact_force.cpp
  joint_torques.cpp
  loop_integrator.cpp
  pid_controller.cpp
  scripted_arm_drive.cpp
  trial_runner.cpp
  world.cpp
)
add_library(causact::control ALIAS causact_control)
target_include_directories(causact_control PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_control PUBLIC causact::biomech causact::objects causact_simbody PRIVATE causact_warnings)

# CVODE is linked statically, whole-archive, with its symbols hidden.
# libSimTKmath exports CPodes' copies of the same C names (N_VNew_Serial, ...);
# libsundials_cvode.a already holds the serial N_Vector and dense solver.
# Whole-archive makes the SUNDIALS definitions part of every binary whatever its
# link order (a regular definition beats a shared library's), and
# --exclude-libs keeps them out of the dynamic symbol table so Simbody's own
# CPodes still binds to its copies (docs/platform.md). Only this archive's: with
# ALL, clang's static sanitizer and libFuzzer runtimes lose their operator new and
# delete to the executable's local symbols (a bad-free at start-up).
find_package(SUNDIALS REQUIRED)
target_link_libraries(causact_control PRIVATE
  "$<LINK_LIBRARY:WHOLE_ARCHIVE,SUNDIALS::cvode_static>")
target_link_options(causact_control INTERFACE -Wl,--exclude-libs,libsundials_cvode.a)
