# control/optimal: optimal-trajectory baselines (direct collocation with Ipopt) on the arm with
# the hand held rigid. Ipopt stays private to this target (its C API clashes with SimTKmath's:
# only the C++ TNLP interface is used).

add_library(causact_optimal
  arm_problem.cpp
  hermite_simpson.cpp
  ipopt_solver.cpp
  optimal_movement.cpp
  optimal_replay.cpp
  optimal_trajectory.cpp
  rigid_arm_model.cpp
)
add_library(causact::optimal ALIAS causact_optimal)
target_include_directories(causact_optimal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_optimal PUBLIC causact::control Eigen3::Eigen PRIVATE causact_warnings)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
target_link_libraries(causact_optimal PRIVATE PkgConfig::IPOPT)
