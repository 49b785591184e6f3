# Shared core: frames, angles, config, clock, logging (bargepilot_core, no LCM). The channel names and
# message checks are in lcmtypes/ (bargepilot_messages); the LCM node, the process shell and the
# scheduler in runtime/. No algorithm lives here.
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
