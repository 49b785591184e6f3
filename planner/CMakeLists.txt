# bargepilot_planner: the waterway graph router, the OMPL open-water planner and route planning
# (RoutePlanner, its methods behind RouteMethod, path post-processing) on bargepilot_charts' chart.
# Boost and OMPL stay out of the public headers.
find_package(Boost 1.71 REQUIRED)
# Debian's ompl.pc / omplConfig.cmake are unreliable (../shared/reference/nlopt_ompl.md §2): locate header and library directly.
find_path(BARGEPILOT_OMPL_INCLUDE_DIR ompl/base/SpaceInformation.h PATHS /usr/include/ompl-1.5 REQUIRED)
find_library(BARGEPILOT_OMPL_LIBRARY NAMES ompl REQUIRED)

add_library(bargepilot_planner
  src/waterway_graph.cpp
  src/path_post.cpp
  src/ompl_planner.cpp
  src/graph_search.cpp
  src/graph_method.cpp
  src/ompl_method.cpp
  src/auto_method.cpp
  src/route_method.cpp
  src/route_planner.cpp
  src/planner_config.cpp
  src/route_geojson.cpp)
target_include_directories(bargepilot_planner PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(bargepilot_planner SYSTEM PRIVATE ${BARGEPILOT_OMPL_INCLUDE_DIR} ${Boost_INCLUDE_DIRS})
target_link_libraries(bargepilot_planner
  PUBLIC bargepilot_charts bargepilot_core
  PRIVATE ${BARGEPILOT_OMPL_LIBRARY} Eigen3::Eigen nlohmann_json::nlohmann_json bargepilot_warnings)

# The bargepilot-planner process shell (written by the lead, planner/app/).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/app/CMakeLists.txt AND TARGET bargepilot_runtime)
  add_subdirectory(app)
endif()
