# tests/learning: one executable per concept; sources listed explicitly (no file(GLOB)).
# fake_worlds.h holds the analytic StageWorld fakes the trainer tests share.
causact_add_test(learning_mlp_test SOURCES mlp_test.cpp LIBS causact::learning)
causact_add_test(learning_coarse_code_test SOURCES coarse_code_test.cpp LIBS causact::learning)
causact_add_test(learning_cascade_test SOURCES cascade_test.cpp LIBS causact::learning)
causact_add_test(learning_replay_store_test SOURCES replay_store_test.cpp LIBS causact::learning)
causact_add_test(learning_location_probe_test SOURCES location_probe_test.cpp
                 LIBS causact::learning)
causact_add_test(learning_schedules_test SOURCES schedules_test.cpp LIBS causact::learning)
causact_add_test(learning_motor_programs_test SOURCES motor_programs_test.cpp
                 LIBS causact::learning)
causact_add_test(learning_plan_activation_test SOURCES plan_activation_test.cpp
                 LIBS causact::learning)
causact_add_test(learning_reach_trainer_test SOURCES reach_trainer_test.cpp LIBS causact::learning)
causact_add_test(learning_simple_trainer_test SOURCES simple_trainer_test.cpp
                 LIBS causact::learning)
causact_add_test(learning_causative_trainer_test SOURCES causative_trainer_test.cpp
                 LIBS causact::learning)
causact_add_test(learning_model_file_test SOURCES model_file_test.cpp LIBS causact::learning)
causact_add_test(learning_trial_record_test SOURCES trial_record_test.cpp LIBS causact::learning)
causact_add_test(learning_stage_test SOURCES stage_test.cpp LIBS causact::learning)
