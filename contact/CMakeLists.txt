# cstate::contact — principal contacts, contact formations, detection, constraints, LCN/MCN.
add_library(cstate_contact
  src/principal_contact.cpp
  src/detect.cpp
  src/validity.cpp
  src/contact_plane.cpp
  src/constraints.cpp
  src/neighbours.cpp
)
add_library(cstate::contact ALIAS cstate_contact)
target_include_directories(cstate_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cstate_contact PUBLIC cstate::kernel nlohmann_json::nlohmann_json PRIVATE cstate_warnings)
