# objects: target objects and the action-recognition module. Sources are listed
# explicitly (no file(GLOB)).
add_library(causact_objects
  action_recognition.cpp
  box_body.cpp
  contact_mesh.cpp
  cylinder.cpp
  door.cpp
  lever.cpp
  object_catalog.cpp
  object_event.cpp
  one_coordinate_object.cpp
  primitive_contact.cpp
  solid_mass_properties.cpp
  squash_plates.cpp
)
add_library(causact::objects ALIAS causact_objects)
target_include_directories(causact_objects PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(causact_objects PUBLIC causact_simbody PRIVATE causact_warnings)
