# bargepilot_autopilot_component: the autopilot on LCM (AutopilotComponent), hostable by a process
# or an in-process host. It links the autopilot library and the runtime only.
add_library(bargepilot_autopilot_component autopilot_component.cpp translate.cpp)
target_include_directories(bargepilot_autopilot_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bargepilot_autopilot_component PUBLIC bargepilot_autopilot bargepilot_runtime
                                                     PRIVATE bargepilot_warnings)
# bargepilot_autopilot_setup: vessel identification and the chart's grounding cost, prepared the
# same way by every host of the autopilot (bargepilot-autopilot, `bargepilot run --in-process`).
add_library(bargepilot_autopilot_setup autopilot_setup.cpp)
target_link_libraries(bargepilot_autopilot_setup PUBLIC bargepilot_autopilot_component PRIVATE bargepilot_identification
                                                  bargepilot_warnings)
if(TARGET bargepilot_charts)
  target_link_libraries(bargepilot_autopilot_setup PRIVATE bargepilot_charts)
  target_compile_definitions(bargepilot_autopilot_setup PRIVATE BARGEPILOT_HAVE_CHARTS=1)
endif()
# bargepilot-autopilot: the thin process (options, priority).
add_executable(bargepilot-autopilot main.cpp)
target_link_libraries(bargepilot-autopilot PRIVATE bargepilot_autopilot_setup bargepilot_warnings)
