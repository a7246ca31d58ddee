// A solver's `ik` and `cuspidal` runs (cuspidal_run.hpp): a pose's configurations as a table,
// a witness of cuspidality as text and JSON.
#include "cli/cuspidal_run.hpp"

#include "cli/progress_report.hpp"
#include "cli/run_support.hpp"

#include <singc/model_sets.hpp>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

namespace singc::detail {
namespace {

using nlohmann::json;

/// Exit code of a search that found no witness.
constexpr int kNoWitness = 5;

json named(const QuadraticSystem& s, const std::vector<double>& values) {
  json out = json::object();
  for (std::size_t q = 0; q < values.size(); ++q)
    if (!s.quantities[q].fixed) out[s.quantities[q].name] = values[q];
  return out;
}

json named(const QuadraticSystem& s, const std::map<int, double>& values) {
  json out = json::object();
  for (const auto& [q, v] : values) out[s.quantities[std::size_t(q)].name] = v;
  return out;
}

std::string text_of(const QuadraticSystem& s, const std::map<int, double>& values) {
  std::ostringstream text;
  text.precision(10);
  for (const auto& [q, v] : values)
    text << (text.tellp() == 0 ? "" : ", ") << s.quantities[std::size_t(q)].name << "=" << v;
  return text.str();
}

/// The configuration's free quantities (those the pose does not give) as NAME=V, ..., but the
/// links' frames of `singc --frames variables` (passive coordinates; JSON has them).
std::string text_of(const QuadraticSystem& s, const std::vector<double>& values,
                    const std::map<int, double>& pose) {
  std::map<int, double> rest;
  for (std::size_t q = 0; q < values.size(); ++q) {
    const SystemQuantity& quantity = s.quantities[q];
    const bool frame = quantity.role == Role::passive && quantity.kind == QuantityKind::coordinate;
    if (!quantity.fixed && !frame && pose.count(int(q)) == 0) rest[int(q)] = values[q];
  }
  return text_of(s, rest);
}

void write_report(const std::string& text, const std::string& file) {
  if (file.empty()) {
    std::cout << text;
    return;
  }
  std::ofstream out(file);
  if (!(out << text)) throw std::runtime_error("cannot write " + file);
}

std::string ik_csv(const IkResult& r, const QuadraticSystem& cspace) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "solution,aspect,det_sign,certified";
  for (const SystemQuantity& q : cspace.quantities)
    if (!q.fixed) csv << "," << q.name;
  csv << "\n";
  for (std::size_t k = 0; k < r.solutions.size(); ++k) {
    const IkSolution& s = r.solutions[k];
    csv << k << "," << s.aspect << "," << s.sign << "," << (s.certified ? 1 : 0);
    for (std::size_t q = 0; q < cspace.quantities.size(); ++q)
      if (!cspace.quantities[q].fixed) csv << "," << s.configuration[q];
    csv << "\n";
  }
  return csv.str();
}

std::string ik_json(const IkResult& r, const QuadraticSystem& cspace,
                    const std::map<int, double>& pose) {
  json solutions = json::array();
  for (const IkSolution& s : r.solutions)
    solutions.push_back({{"configuration", named(cspace, s.configuration)},
                         {"aspect", s.aspect},
                         {"det_sign", s.sign},
                         {"certified", s.certified}});
  json out = {{"pose", named(cspace, pose)}, {"proven", r.proven}, {"solutions", solutions}};
  if (!r.proven) out["reason"] = r.reason;
  return out.dump(2) + "\n";
}

std::string aspects_text(const IkResult& r) {
  std::string out;
  for (const IkSolution& s : r.solutions)
    out += (out.empty() ? "" : ", ") + std::to_string(s.aspect);
  return out;
}

json cuspidal_json(const CuspidalResult& r, const QuadraticSystem& cspace) {
  json out = {{"cuspidal", r.cuspidal}};
  if (r.cuspidal) {
    out["pose"] = named(cspace, r.pose);
    out["configurations"] = {named(cspace, r.configurations[0]),
                             named(cspace, r.configurations[1])};
    out["aspect"] = r.aspect;
    json path = json::array();
    for (const std::vector<double>& w : r.path.waypoints) path.push_back(named(cspace, w));
    out["path"] = path;
  }
  json tried = json::array();
  for (const PoseTried& t : r.tried) {
    json configurations = json::array();
    for (const std::vector<double>& c : t.configurations)
      configurations.push_back(named(cspace, c));
    tried.push_back({{"pose", named(cspace, t.pose)},
                     {"configurations", configurations},
                     {"aspects", t.aspects},
                     {"proven", t.proven}});
  }
  out["poses_without_witness"] = tried;
  out["poses_not_proven"] = r.unproven;
  return out;
}

/// The set `cusp`, searched whole, when the model has one (a 3R positioning arm) and no joint
/// is fixed (a fixed first joint contradicts the set's own, at 0).
std::optional<CuspPoints> search_cusp_points(const Model& model, const CliOptions& options) {
  const SystemModel* set = find_system(model, cusp_set);
  if (set == nullptr || !options.binding.fixes.empty()) return std::nullopt;
  return find_cusp_points(bind_system(model, *set, options), options.solver);
}

json cusp_json(const CuspPoints& cusp, const QuadraticSystem& cspace) {
  json boxes = json::array();
  for (const std::vector<Interval>& box : cusp.boxes) {
    json quantities = json::object();
    for (std::size_t q = 0; q < box.size(); ++q)
      quantities[cspace.quantities[q].name] = {box[q].lo, box[q].hi};
    boxes.push_back(quantities);
  }
  return {{"complete", cusp.complete}, {"boxes", boxes}};
}

/// What the set `cusp` says: for a generic 3R arm, no cusp point proves it not cuspidal.
std::string cusp_text(const CuspPoints& cusp, double sigma) {
  std::ostringstream text;
  if (!cusp.complete)
    text << "cusp points: the search of the set cusp stopped early (" << cusp.boxes.size()
         << " boxes so far)";
  else if (cusp.boxes.empty())
    text << "cusp points: none (the set cusp is empty: its search at sigma " << sigma
         << " is complete and kept no box, epsilon aside), so a generic 3R arm without joint "
            "limits is not cuspidal (Salunkhe et al. 2022)";
  else
    text << "cusp points: " << cusp.boxes.size() << " boxes of the set cusp at sigma " << sigma
         << " (where three configurations of a pose may meet, or where the inverse set is not "
            "smooth; `cusp` lists them)";
  return text.str();
}

/// `compute` with progress on stderr, its refusals (std::invalid_argument) usage errors of `set`.
template <class Compute>
auto with_progress(const std::string& set, const CliOptions& options, const Compute& compute) {
  ProgressReport report(options.progress, std::cerr);
  try {
    return compute(report.for_phases());
  } catch (const std::invalid_argument& e) {
    throw UsageError(set + ": " + e.what());
  }
}

}  // namespace

int run_ik(const Model& model, const CliOptions& options) {
  const AspectSystems systems = bind_aspect_systems(model, options);
  const QuadraticSystem& cspace = systems.cspace;
  const IkResult result = with_progress("ik", options, [&](const PhaseProgressCallback& progress) {
    return inverse_kinematics(cspace, systems.boundary, options.ik_pose, options.solver, progress);
  });
  if (!result.complete) {
    std::fprintf(stderr, "ik: the paving stopped after %zu boxes, before it was complete\n",
                 result.paved_boxes);
    return finished(false);
  }
  write_report(options.format == ResultFormat::json ? ik_json(result, cspace, options.ik_pose)
                                                    : ik_csv(result, cspace),
               options.out);
  const std::string proof = result.proven ? "proven every one (each certified, their boxes apart)"
                                          : "not proven every one: " + result.reason;
  std::fprintf(stderr,
               "ik: %zu configurations, %s; aspects %s (-1: not proven in one); the paving: %zu "
               "boxes tested; %.2f s\n",
               result.solutions.size(), proof.c_str(), aspects_text(result).c_str(),
               result.paved_boxes, result.seconds);
  return 0;
}

int run_cuspidal(const Model& model, const CliOptions& options) {
  const AspectSystems systems = bind_aspect_systems(model, options);
  const QuadraticSystem& cspace = systems.cspace;
  const CuspidalResult result =
      with_progress("cuspidal", options, [&](const PhaseProgressCallback& progress) {
        return find_cuspidal(cspace, systems.boundary, options.cuspidal_query, options.solver,
                             progress);
      });
  // Not after a run stopped early: the same limit would stop this search too.
  const std::optional<CuspPoints> cusp =
      result.complete || result.cuspidal ? search_cusp_points(model, options) : std::nullopt;
  if (!options.out.empty()) {
    json out = cuspidal_json(result, cspace);
    if (cusp) out["cusp_points"] = cusp_json(*cusp, cspace);
    write_report(out.dump(2) + "\n", options.out);
  }
  if (!result.complete && !result.cuspidal) {
    std::fprintf(stderr, "cuspidal: stopped after %zu poses without a witness\n",
                 result.tried.size());
    return finished(false);
  }
  std::ostringstream text;
  text.precision(10);
  if (result.cuspidal) {
    text << "cuspidal: the pose " << text_of(cspace, result.pose) << " has two configurations, "
         << text_of(cspace, result.configurations[0], result.pose) << " and "
         << text_of(cspace, result.configurations[1], result.pose);
    if (result.aspect >= 0)
      text << ", both in aspect " << result.aspect << " (free of " << systems.boundary.set
           << " singularities), joined by a path of " << result.path.waypoints.size()
           << " waypoints through it";
    else
      text << ", joined by a straight segment of the joint space proven free of "
           << systems.boundary.set << " singularities (" << result.path.boxes_crossed << " boxes, "
           << result.path.waypoints.size() << " waypoints): one aspect";
  } else {
    text << "no witness in " << result.tried.size() << " poses (not a proof that the robot is "
         << "not cuspidal); " << result.unproven
         << " of them skipped: their configurations were not proven";
    if (result.paved_boxes == 0 && !result.tried.empty())
      text << "; the aspects were not paved (more than 4 free quantities): only straight "
              "segments between configurations of one sign of det M were tried";
  }
  if (cusp) text << "\n" << cusp_text(*cusp, options.solver.sigma);
  std::cout << text.str() << "\n";
  std::fprintf(stderr, "cuspidal: %zu poses tried, the paving: %zu boxes tested; %.2f s",
               result.tried.size() + (result.cuspidal ? 1 : 0), result.paved_boxes, result.seconds);
  if (cusp) std::fprintf(stderr, "; the set cusp: %.2f s", cusp->seconds);
  std::fprintf(stderr, "\n");
  return result.cuspidal ? 0 : kNoWitness;
}

}  // namespace singc::detail
