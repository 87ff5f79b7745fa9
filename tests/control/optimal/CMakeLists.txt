causact_add_test(control_optimal_rigid_arm_model_test SOURCES rigid_arm_model_test.cpp
  LIBS causact::optimal causact::control causact::objects)
causact_add_test(control_optimal_collocation_test SOURCES collocation_test.cpp
  LIBS causact::optimal causact::control causact::objects)
causact_add_test(control_optimal_movement_test SOURCES optimal_movement_test.cpp
  LIBS causact::optimal causact::control causact::objects)
