# The body: arm, passive hand, taxels (Simbody), and the Simbody-free tactile classifier.

add_library(causact_tactile
  taxel_layout.cpp
  tactile_classifier.cpp
)
add_library(causact::tactile ALIAS causact_tactile)
target_include_directories(causact_tactile PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_tactile PRIVATE causact_warnings)

add_library(causact_biomech
  arm_hand.cpp
  arm_kinematics.cpp
  joint_passive_forces.cpp
  simbody_body_contacts.cpp
  taxel_sensor.cpp
)
add_library(causact::biomech ALIAS causact_biomech)
target_include_directories(causact_biomech PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(causact_biomech PUBLIC causact::tactile causact_simbody PRIVATE causact_warnings)
