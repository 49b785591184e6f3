# bargepilot_planner_component: the planner on LCM (PlannerComponent), hostable by a process or an
# in-process host.
add_library(bargepilot_planner_component planner_component.cpp)
target_include_directories(bargepilot_planner_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bargepilot_planner_component PUBLIC bargepilot_planner bargepilot_runtime
                                                   PRIVATE bargepilot_warnings)
# bargepilot-planner: the thin process.
add_executable(bargepilot-planner main.cpp)
target_link_libraries(bargepilot-planner PRIVATE bargepilot_planner_component bargepilot_warnings)
