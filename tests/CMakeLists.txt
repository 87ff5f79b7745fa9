# Every file under tests/ is a registered test; tests mirror the source tree.
find_package(GTest REQUIRED)
include(GoogleTest)

# causact_add_test(NAME SOURCES src... LIBS lib...)
function(causact_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main causact_warnings)
  # TIMEOUT guards against hangs; it is not a speed target (benchmarks are). The smoke
  # curriculum test (a curriculum, then its models evaluated again on one thread) took
  # 204 s on a 2-core host running at a third of its usual speed.
  # LABELS the folder (learning, studies, ...): the sanitized build's test presets choose by
  # it (CMakePresets.json); CAUSACT_TESTS_<folder> lists the folder's executables
  get_filename_component(folder ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 LABELS ${folder})
  set_property(GLOBAL APPEND PROPERTY CAUSACT_TESTS_${folder} ${name})
endfunction()

add_subdirectory(biomech)
add_subdirectory(retina)
add_subdirectory(objects)
add_subdirectory(learning)
add_subdirectory(control)
add_subdirectory(studies)
add_subdirectory(scripts)
add_subdirectory(fuzz)

# The learner's unit tests (Eigen only, no physics): what CI builds and runs under the
# sanitizers (scripts/test-sanitized.sh).
get_property(learning_tests GLOBAL PROPERTY CAUSACT_TESTS_learning)
add_custom_target(learning_unit_tests DEPENDS ${learning_tests})
