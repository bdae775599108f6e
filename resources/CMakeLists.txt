# Shipped data compiled into the programs. configure_file re-runs when a listed file changes.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/devices/default.json TALUS_DEFAULT_PROFILE_JSON)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/devices/paper.json TALUS_PAPER_PROFILE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/devices/default.json ${CMAKE_CURRENT_SOURCE_DIR}/devices/paper.json)
configure_file(embedded_resources.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_resources.cpp @ONLY)
add_library(talus_resources STATIC ${CMAKE_CURRENT_BINARY_DIR}/embedded_resources.cpp)
target_include_directories(talus_resources PUBLIC include)
