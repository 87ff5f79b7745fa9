# Fuzzing the readers of what users hand causact (tests/fuzz/README.md). The inputs each
# target reads are fuzz_inputs.cpp; the regression test runs them on every stored input (the
# seed corpora and the inputs that once crashed) in every build. The libFuzzer executables are
# built only with CAUSACT_FUZZ (clang; CMakePresets.json, preset "fuzz").
add_library(causact_fuzz_inputs STATIC fuzz_inputs.cpp)
target_link_libraries(causact_fuzz_inputs PUBLIC causact::studies PRIVATE causact_warnings)
target_include_directories(causact_fuzz_inputs PUBLIC ${PROJECT_SOURCE_DIR})

causact_add_test(fuzz_regression_test SOURCES fuzz_regression_test.cpp LIBS causact_fuzz_inputs)
target_compile_definitions(fuzz_regression_test PRIVATE
                           CAUSACT_FUZZ_INPUTS="${CMAKE_CURRENT_SOURCE_DIR}")

if(CAUSACT_FUZZ)
  foreach(target config locations model_file trial_directory)
    add_executable(fuzz_${target} fuzz_${target}.cpp)
    target_link_libraries(fuzz_${target} PRIVATE causact_fuzz_inputs)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
