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
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

add_subdirectory(biomech)
add_subdirectory(retina)
add_subdirectory(objects)
add_subdirectory(learning)
add_subdirectory(control)
add_subdirectory(studies)
add_subdirectory(scripts)
