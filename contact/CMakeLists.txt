# cstate::contact — principal contacts, contact formations, detection, constraints, LCN/MCN.
add_library(cstate_contact
  src/principal_contact.cpp
  src/detect.cpp
  src/validity.cpp
  src/contact_plane.cpp
  src/constraints.cpp
  src/neighbours.cpp
  src/path.cpp
  src/certify.cpp
  src/sampling.cpp
  src/relax.cpp
  src/roadmap.cpp
  src/regions.cpp
)
add_library(cstate::contact ALIAS cstate_contact)
target_include_directories(cstate_contact PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cstate_contact PUBLIC cstate::kernel PRIVATE Boost::boost cstate_warnings)

# cstate::contact_io — JSON forms of the vocabulary (the only target that needs nlohmann_json).
add_library(cstate_contact_io src/io/json.cpp)
add_library(cstate::contact_io ALIAS cstate_contact_io)
target_link_libraries(cstate_contact_io PUBLIC cstate::contact nlohmann_json::nlohmann_json PRIVATE cstate_warnings)
