# bargepilot_autopilot_component: the autopilot on LCM (AutopilotComponent), hostable by a process
# or an in-process host. It links the autopilot library and the runtime only.
add_library(bargepilot_autopilot_component autopilot_component.cpp translate.cpp)
target_include_directories(bargepilot_autopilot_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bargepilot_autopilot_component PUBLIC bargepilot_autopilot bargepilot_runtime
                                                     PRIVATE bargepilot_warnings)
# bargepilot-autopilot: the thin process (identification, the chart's grounding cost, priority).
add_executable(bargepilot-autopilot main.cpp)
target_link_libraries(bargepilot-autopilot PRIVATE bargepilot_autopilot_component bargepilot_identification
                                                   bargepilot_warnings)
if(TARGET bargepilot_charts)
  target_link_libraries(bargepilot-autopilot PRIVATE bargepilot_charts)
  target_compile_definitions(bargepilot-autopilot PRIVATE BARGEPILOT_HAVE_CHARTS=1)
endif()
