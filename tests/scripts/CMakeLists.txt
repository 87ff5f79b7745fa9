# Helper scripts under scripts/, run on small hand-made inputs.
add_test(NAME scripts_map_transfer
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/map_transfer_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/map-transfer.py)
set_tests_properties(scripts_map_transfer PROPERTIES TIMEOUT 60)
add_test(NAME scripts_draw_validation
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/draw_validation_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/draw-validation-locations.py)
set_tests_properties(scripts_draw_validation PROPERTIES TIMEOUT 60)
add_test(NAME install_and_run_from_prefix
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(install_and_run_from_prefix PROPERTIES TIMEOUT 300)
add_test(NAME notebooks_execute
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/notebooks_test.sh $<TARGET_FILE:causact>
                 ${PROJECT_SOURCE_DIR}/notebooks_data)
set_tests_properties(notebooks_execute PROPERTIES TIMEOUT 300)
add_test(NAME sweep_parallel_slurm_lines_merge
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/sweep_test.sh $<TARGET_FILE:causact>)
set_tests_properties(sweep_parallel_slurm_lines_merge PROPERTIES TIMEOUT 600)
add_test(NAME sweep_on_one_node_slurm
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/slurm_test.sh $<TARGET_FILE:causact>)
set_tests_properties(sweep_on_one_node_slurm PROPERTIES TIMEOUT 900 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
add_test(NAME hostile_inputs_refused
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/hostile_inputs_test.sh $<TARGET_FILE:causact>)
set_tests_properties(hostile_inputs_refused PROPERTIES TIMEOUT 300)
add_test(NAME curriculum_stop_and_resume
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/resume_test.sh $<TARGET_FILE:causact>)
set_tests_properties(curriculum_stop_and_resume PROPERTIES TIMEOUT 600)
