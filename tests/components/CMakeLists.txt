# The process components hosted in one process on memq://, driven by a single-threaded host.
if(TARGET bargepilot_plant_component AND TARGET bargepilot_autopilot_component)
  bargepilot_add_test(components_test
    SOURCES one_process_test.cpp
    LIBS bargepilot_plant_component bargepilot_autopilot_component bargepilot_identification)
endif()
