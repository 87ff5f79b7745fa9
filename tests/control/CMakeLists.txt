causact_add_test(control_scripted_contact_test SOURCES scripted_contact_test.cpp
  LIBS causact::control causact::objects)
causact_add_test(control_dynamics_terms_test SOURCES dynamics_terms_test.cpp
  LIBS causact::control causact::objects)
causact_add_test(control_pid_controller_test SOURCES pid_controller_test.cpp
  LIBS causact::control causact::objects)
causact_add_test(control_loop_integrator_test SOURCES loop_integrator_test.cpp
  LIBS causact::control causact::objects)
causact_add_test(control_trial_runner_test SOURCES trial_runner_test.cpp
  LIBS causact::control causact::objects)
causact_add_test(control_hand_contact_force_test SOURCES hand_contact_force_test.cpp
  LIBS causact::control causact::objects)
causact_add_test(control_perturbation_schedule_test SOURCES perturbation_schedule_test.cpp
  LIBS causact::control)
causact_add_test(control_feedforward_test SOURCES feedforward_test.cpp
  LIBS causact::control causact::objects)
add_subdirectory(optimal)
