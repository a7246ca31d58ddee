// A solver's `clearance` run (clearance_run.hpp).
#include "cli/clearance_run.hpp"

#include <singc/clearance.hpp>

#include "cli/run_support.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace singc::detail {
namespace {

/// JSON's numbers have no infinity: an upper bound never proven is null.
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

nlohmann::json as_json(const ClearanceResult& r, const QuadraticSystem& cspace) {
  nlohmann::json out;
  out["lower"] = r.lower;
  out["upper"] = number_or_null(r.upper);
  nlohmann::json over = nlohmann::json::array();
  for (const int q : r.over) over.push_back(cspace.quantities[std::size_t(q)].name);
  out["over"] = over;
  nlohmann::json nearest = nlohmann::json::object();
  for (std::size_t q = 0; q < r.nearest.size(); ++q)
    nearest[cspace.quantities[q].name] = number_or_null(r.nearest[q]);
  out["nearest"] = r.nearest.empty() ? nlohmann::json(nullptr) : nearest;
  out["complete"] = r.complete;
  return out;
}

std::string as_text(const ClearanceResult& r, const QuadraticSystem& cspace,
                    const std::string& boundary) {
  std::ostringstream text;
  text.precision(10);
  text << "distance to " << boundary << " singularities over";
  for (std::size_t k = 0; k < r.over.size(); ++k)
    text << (k == 0 ? " " : ", ") << cspace.quantities[std::size_t(r.over[k])].name;
  text << ": [" << r.lower << ", " << r.upper << "]\n";
  if (r.nearest.empty()) {
    text << "nearest: none found\n";
    return text.str();
  }
  text << "nearest:";
  for (std::size_t q = 0; q < r.nearest.size(); ++q)
    text << " " << cspace.quantities[q].name << "=" << r.nearest[q];
  text << "\n";
  return text.str();
}

}  // namespace

int run_clearance(const Model& model, const CliOptions& options) {
  // References, not structured bindings: Debian's clang (the sanitized build) does not let a
  // lambda capture those.
  const AspectSystems systems = bind_aspect_systems(model, options);
  const QuadraticSystem& cspace = systems.cspace;
  const QuadraticSystem& boundary = systems.boundary;
  ClearanceResult result;
  try {
    result = clearance(cspace, boundary, options.clearance_query, options.solver);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("clearance: ") + e.what());
  }
  const std::string report = options.format == ResultFormat::json
                                 ? as_json(result, cspace).dump(2) + "\n"
                                 : as_text(result, cspace, boundary.set);
  if (options.out.empty()) {
    std::cout << report;
  } else {
    std::ofstream file(options.out);
    if (!(file << report)) throw std::runtime_error("cannot write " + options.out);
  }
  std::fprintf(stderr, "clearance: [%.10g, %.10g], %zu boxes, %.2f s\n", result.lower, result.upper,
               result.boxes, result.seconds);
  return finished(result.complete);
}

}  // namespace singc::detail
