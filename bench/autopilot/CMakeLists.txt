bargepilot_add_bench(autopilot_bench SOURCES autopilot_bench.cpp LIBS bargepilot_autopilot)
if(TARGET bargepilot_charts AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/chart_colav_bench.cpp)
  bargepilot_add_bench(autopilot_chart_bench SOURCES chart_colav_bench.cpp LIBS bargepilot_autopilot bargepilot_charts)
endif()
