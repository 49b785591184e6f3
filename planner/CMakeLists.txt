# bargepilot_planner: Inland ENC charts (GDAL S-57), the chart-backed WaterModel, the waterway graph
# router and the OMPL open-water planner. GDAL, Boost and OMPL stay out of the public headers.
find_package(GDAL 3.4 REQUIRED)
find_package(Boost 1.71 REQUIRED)
# Debian's ompl.pc / omplConfig.cmake are unreliable (nlopt_ompl.md §2): locate header and library directly.
find_path(BARGEPILOT_OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATHS /usr/include/ompl-1.5 REQUIRED)
find_library(BARGEPILOT_OMPL_LIBRARY NAMES ompl REQUIRED)

add_library(bargepilot_planner
  src/s57_dictionary.cpp
  src/chart.cpp
  src/chart_loader.cpp
  src/demo_chart.cpp
  src/waterway_graph.cpp
  src/path_post.cpp
  src/ompl_planner.cpp
  src/route_planner.cpp
  src/planner_config.cpp
  src/geojson_export.cpp)
target_include_directories(bargepilot_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(bargepilot_planner SYSTEM PRIVATE ${BARGEPILOT_OMPL_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
target_link_libraries(bargepilot_planner
  PUBLIC bargepilot_core
  PRIVATE GDAL::GDAL ${BARGEPILOT_OMPL_LIBRARY} Eigen3::Eigen nlohmann_json::nlohmann_json bargepilot_warnings)
# The project's Inland ENC dictionary (planner/data, see its README); BARGEPILOT_S57_CSV overrides it.
target_compile_definitions(bargepilot_planner PRIVATE
  BARGEPILOT_PLANNER_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Boost.Geometry 1.74's rescale policy trips GCC 12's -Wmaybe-uninitialized after inlining (a false
# positive inside boost/geometry/policies/robustness, not in our code).
set_source_files_properties(src/demo_chart.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)

# The bargepilot-planner process shell (written by the lead, planner/app/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt AND TARGET bargepilot_runtime)
  add_subdirectory(app)
endif()
