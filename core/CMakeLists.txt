# Shared core: frames, angles, config, clock, logging (bargepilot_core, no LCM) and, until they move
# to the messages library, the channel names and message checks (bargepilot_core_lcm). The LCM node,
# the process shell and the scheduler are in runtime/. No algorithm lives here.
add_library(bargepilot_core
  src/frames.cpp
  src/config.cpp
  src/clock.cpp
  src/log.cpp)
target_include_directories(bargepilot_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bargepilot_core
  PUBLIC yaml-cpp ${GeographicLib_LIBRARIES} spdlog::spdlog fmt::fmt
  PRIVATE bargepilot_warnings)
target_include_directories(bargepilot_core SYSTEM PUBLIC ${GeographicLib_INCLUDE_DIRS})

add_library(bargepilot_core_lcm src/message_checks.cpp)
target_include_directories(bargepilot_core_lcm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include_lcm)
target_link_libraries(bargepilot_core_lcm PUBLIC bargepilot_core bargepilot_lcmtypes PRIVATE bargepilot_warnings)
