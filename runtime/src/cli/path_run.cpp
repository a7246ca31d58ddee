// A solver's `path` run (path_run.hpp): the waypoints as CSV, one column per quantity that is
// not fixed, and what keeps the ends apart when no path joins them.
#include "cli/path_run.hpp"

#include "cli/progress_report.hpp"
#include "cli/run_support.hpp"

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace singc::detail {
namespace {

/// Exit code of ends that lie apart.
constexpr int kApart = 4;

std::string waypoints_csv(const PathResult& r, const QuadraticSystem& cspace) {
  std::ostringstream csv;
  csv.precision(17);
  std::vector<std::size_t> columns;
  for (std::size_t q = 0; q < cspace.quantities.size(); ++q)
    if (!cspace.quantities[q].fixed) columns.push_back(q);
  for (std::size_t c = 0; c < columns.size(); ++c)
    csv << (c == 0 ? "" : ",") << cspace.quantities[columns[c]].name;
  csv << "\n";
  for (const std::vector<double>& row : r.waypoints) {
    for (std::size_t c = 0; c < columns.size(); ++c) csv << (c == 0 ? "" : ",") << row[columns[c]];
    csv << "\n";
  }
  return csv.str();
}

std::string measured_names(const PathResult& r, const QuadraticSystem& cspace) {
  std::string out;
  for (std::size_t k = 0; k < r.measured.size(); ++k)
    out += (k == 0 ? "" : ", ") + cspace.quantities[std::size_t(r.measured[k])].name;
  return out;
}

/// Why the ends lie apart, for stderr.
std::string apart_message(const PathResult& r, const PathQuery& query, const std::string& set,
                          double sigma) {
  std::ostringstream text;
  if (r.from_region == r.to_region) {
    text << "path: no path keeps " << query.clearance << " from every box the " << set
         << " set may cross in region " << r.from_region << " of --from and --to";
    return text.str();
  }
  text << "path: --from lies in region " << r.from_region << ", --to in region " << r.to_region;
  if (r.proven_apart())
    text << "; proven apart: det M is " << (r.from_sign > 0 ? "positive" : "negative")
         << " at --from and " << (r.to_sign > 0 ? "positive" : "negative")
         << " at --to, so every path between them meets the " << set << " set";
  else
    text << "; not proven apart: the regions may join through boxes the paving could not "
            "decide at sigma "
         << sigma;
  return text.str();
}

}  // namespace

int run_path(const Model& model, const CliOptions& options) {
  // References, not structured bindings: Debian's clang (the sanitized build) does not let a
  // lambda capture those.
  const AspectSystems systems = bind_aspect_systems(model, options);
  const QuadraticSystem& cspace = systems.cspace;
  const QuadraticSystem& boundary = systems.boundary;
  PathResult result;
  {
    ProgressReport report(options.progress, std::cerr);
    try {
      result = find_path(cspace, boundary, options.path_query, options.solver, report.for_phases());
    } catch (const std::invalid_argument& e) {
      throw UsageError(std::string("path: ") + e.what());
    }
  }
  if (result.outcome == PathOutcome::incomplete) {
    std::fprintf(stderr, "path: the paving stopped after %zu boxes, before it was complete\n",
                 result.paved_boxes);
    return finished(false);
  }
  if (result.outcome == PathOutcome::apart) {
    std::fprintf(
        stderr, "%s\n",
        apart_message(result, options.path_query, boundary.set, options.solver.sigma).c_str());
    return kApart;
  }
  const std::string csv = waypoints_csv(result, cspace);
  if (options.out.empty()) {
    std::cout << csv;
  } else {
    std::ofstream file(options.out);
    if (!(file << csv)) throw std::runtime_error("cannot write " + options.out);
  }
  std::fprintf(stderr,
               "path: %zu waypoints, length %.6g (over %s), %zu boxes crossed, smallest clearance "
               "at least %.6g, in region %d; the paving: %zu boxes tested; %.2f s\n",
               result.waypoints.size(), result.length, measured_names(result, cspace).c_str(),
               result.boxes_crossed, result.smallest_clearance, result.from_region,
               result.paved_boxes, result.seconds);
  return 0;
}

}  // namespace singc::detail
