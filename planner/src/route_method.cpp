// The route-method factory: one object per method name.
#include "bargepilot/planner/route_method.hpp"

#include <stdexcept>

#include "bargepilot/planner/auto_method.hpp"
#include "bargepilot/planner/graph_method.hpp"
#include "bargepilot/planner/ompl_method.hpp"

namespace bargepilot::planner {

const std::vector<std::string>& route_method_names() {
  static const std::vector<std::string> kNames = {"graph", "ompl", "auto"};
  return kNames;
}

std::unique_ptr<const RouteMethod> make_route_method(const std::string& name, const std::string& key) {
  if (name == "graph") return std::make_unique<GraphMethod>();
  if (name == "ompl") return std::make_unique<OmplMethod>();
  if (name == "auto") return std::make_unique<AutoMethod>();
  throw std::invalid_argument(key + " '" + name + "' is not a route method (graph, ompl or auto)");
}

}  // namespace bargepilot::planner
