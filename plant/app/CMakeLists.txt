# bargepilot_plant_component: the plant on LCM (PlantComponent), hostable by a process or an
# in-process host. MMG targets in autopilot mode are steered by the autopilot library in-process,
# their models identified from the plant's (bargepilot_identification).
add_library(bargepilot_plant_component plant_component.cpp plant_component_config.cpp translate.cpp
                                       target_autopilot.cpp)
target_include_directories(bargepilot_plant_component PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bargepilot_plant_component PUBLIC bargepilot_plant bargepilot_autopilot bargepilot_runtime
                                                 PRIVATE bargepilot_identification bargepilot_warnings)
# bargepilot_plant_setup: the water (charts from the charts library's loader), frame and target
# autopilots every host of the plant prepares the same way (bargepilot-plant, `bargepilot run --in-process`).
add_library(bargepilot_plant_setup plant_setup.cpp)
target_link_libraries(bargepilot_plant_setup PUBLIC bargepilot_plant_component PRIVATE bargepilot_charts
                                             bargepilot_warnings)
# bargepilot-plant: the thin process.
add_executable(bargepilot-plant main.cpp)
target_link_libraries(bargepilot-plant PRIVATE bargepilot_plant_setup bargepilot_warnings)
