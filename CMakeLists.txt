# causact: effect-based motor learning on a Simbody arm (Lee-Hand & Knott 2015).
cmake_minimum_required(VERSION 3.25)
project(causact VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CAUSACT_BUILD_TESTS "Build the causact test suite" ON)
# Sanitizers for every target (CMakePresets.json, preset "sanitize"): e.g. "address,undefined".
set(CAUSACT_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list; empty: none")
# libFuzzer targets (clang only; CMakePresets.json, preset "fuzz"; tests/fuzz/README.md): every
# library instrumented for coverage and checked by AddressSanitizer.
option(CAUSACT_FUZZ "Build the libFuzzer targets of tests/fuzz (clang)" OFF)
if(CAUSACT_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(CAUSACT_SANITIZE)
  add_compile_options(-fsanitize=${CAUSACT_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${CAUSACT_SANITIZE})
endif()

find_package(Simbody REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(PNG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Simbody's State changes layout under NDEBUG (Debian built it without NDEBUG):
# every target that includes a Simbody header must be compiled with -UNDEBUG.
add_library(causact_simbody INTERFACE)
target_include_directories(causact_simbody SYSTEM INTERFACE ${Simbody_INCLUDE_DIR})
target_link_libraries(causact_simbody INTERFACE ${Simbody_LIBRARIES})
target_compile_options(causact_simbody INTERFACE -UNDEBUG -Wno-array-bounds -Wno-deprecated-declarations)

# Warnings for our own code.
add_library(causact_warnings INTERFACE)
target_compile_options(causact_warnings INTERFACE -Wall -Wextra -Wno-unused-parameter)

# The commit this build is made from, for every output's version (studies/version.h.in):
# read when CMake configures (scripts/build.sh configures on every build).
set(CAUSACT_COMMIT "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND EXISTS "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND "${GIT_EXECUTABLE}" describe --always --dirty --abbrev=12
                  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                  OUTPUT_VARIABLE git_describe OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE git_result ERROR_QUIET)
  if(git_result EQUAL 0 AND NOT git_describe STREQUAL "")
    set(CAUSACT_COMMIT "${git_describe}")
  endif()
endif()
message(STATUS "causact ${PROJECT_VERSION}+${CAUSACT_COMMIT}")
# The plot scripts, installed to share/causact and compiled into the binary as text.
set(CAUSACT_PLOT_SCRIPTS notebooks_data/figure7.py notebooks_data/failure_attribution.py
    notebooks_data/plot_trial.py notebooks_data/filmstrip.py notebooks_data/learned_vs_optimal.py
    notebooks_data/merged_figure7.py)
include(cmake/EmbedPlotScripts.cmake)
causact_embed_plot_scripts(${CMAKE_BINARY_DIR}/generated/causact/embedded_plot_scripts.cpp
                           ${PROJECT_SOURCE_DIR} ${CAUSACT_PLOT_SCRIPTS})
configure_file(studies/version.h.in ${CMAKE_BINARY_DIR}/generated/causact/version.h @ONLY)

add_subdirectory(biomech)
add_subdirectory(biomech/retina)
add_subdirectory(objects)
add_subdirectory(learning)
add_subdirectory(control)
add_subdirectory(control/optimal)
add_subdirectory(studies)

# cmake --install build --prefix P: P/bin/causact, the plot scripts and example configs in
# P/share/causact (the binary runs those, beside its own bin/, before its compiled-in copies), the guide in
# P/share/doc/causact.
include(GNUInstallDirs)
install(TARGETS causact RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(FILES ${CAUSACT_PLOT_SCRIPTS} scripts/map-transfer.py scripts/draw-validation-locations.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/causact)
install(DIRECTORY notebooks_data/configs/ DESTINATION ${CMAKE_INSTALL_DATADIR}/causact/configs)
install(FILES notebooks_data/curriculum.ipynb notebooks_data/failure_study.ipynb
        notebooks_data/dynamics_study.ipynb notebooks_data/learned_vs_optimal.ipynb DESTINATION ${CMAKE_INSTALL_DATADIR}/causact/notebooks)
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(FILES notebooks_data/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}/notebooks_data)

if(CAUSACT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
