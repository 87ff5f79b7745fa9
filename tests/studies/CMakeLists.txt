causact_add_test(studies_cli_test SOURCES cli_test.cpp
  LIBS causact_retina causact_learning nlohmann_json::nlohmann_json)
target_compile_definitions(studies_cli_test PRIVATE CAUSACT_BINARY="$<TARGET_FILE:causact>")
add_dependencies(studies_cli_test causact)
causact_add_test(studies_statistics_test SOURCES statistics_test.cpp LIBS causact_studies)
