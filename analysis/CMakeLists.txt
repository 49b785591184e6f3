# Performance indices and log analysis.
#   bargepilot_analysis      LCM-free core: indices, encounter classification, CSV, JSON
#   bargepilot_analysis_log  reads .lcmlog files (and live events) into a RunRecord
add_library(bargepilot_analysis
  src/run_record.cpp
  src/geometry.cpp
  src/encounter.cpp
  src/index_series.cpp
  src/performance_indices.cpp
  src/voyage_indices.cpp
  src/safety_indices.cpp
  src/encounter_indices.cpp
  src/autopilot_health.cpp
  src/manoeuvre_indices.cpp
  src/summary_json.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/csv_export.cpp)
  target_sources(bargepilot_analysis PRIVATE src/csv_export.cpp)
endif()
target_include_directories(bargepilot_analysis PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# One definition each, from the libraries that own them: the COLREGS situation index uses the
# autopilot's classifier (encounter.hpp) and hull contact/clearance its hull outlines
# (autopilot/hull_geometry.hpp), so the indices and the controller cannot disagree; manoeuvring-trial
# figures use the plant library's definitions (manoeuvre_indices.hpp). The autopilot is PUBLIC because
# users of the indices (`bargepilot run`'s collision check) call the same hull geometry.
target_link_libraries(bargepilot_analysis
  PUBLIC bargepilot_core bargepilot_water bargepilot_autopilot nlohmann_json::nlohmann_json
  PRIVATE bargepilot_plant bargepilot_warnings)

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/log_reader.cpp)
  add_library(bargepilot_analysis_log src/log_reader.cpp)
  target_include_directories(bargepilot_analysis_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include_log)
  target_link_libraries(bargepilot_analysis_log
    PUBLIC bargepilot_analysis
    PRIVATE bargepilot_lcmtypes lcm bargepilot_warnings)
endif()

# tools/commands/analyze.cpp needs the log reader. tools/ is configured after this directory, so
# the link is added once the whole tree is configured (harmless if tools/ also links it).
function(_bargepilot_link_analyze_command)
  if(TARGET bargepilot AND TARGET bargepilot_analysis_log)
    target_link_libraries(bargepilot PRIVATE bargepilot_analysis_log)
  endif()
endfunction()
cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL _bargepilot_link_analyze_command)
