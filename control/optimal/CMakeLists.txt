# control/optimal: optimal-trajectory baselines (direct collocation with Ipopt) on the arm with
# the hand held rigid. Ipopt stays private to this target.

add_library(causact_optimal
  rigid_arm_model.cpp
)
add_library(causact::optimal ALIAS causact_optimal)
target_include_directories(causact_optimal PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_optimal PUBLIC causact::biomech Eigen3::Eigen PRIVATE causact_warnings)
