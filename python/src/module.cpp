// singc._singc: the compiler and the runtime in the Python process. Python's singc package
// (python/singc/__init__.py) wraps these in its documented API; this file only turns its
// arguments into the runtime's and the search's results into numpy arrays. A search runs on a
// thread of its own while the calling thread waits without the GIL, taking it back every
// 50 ms to let Python see Ctrl-C, which stops the search and returns what it found.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <singc/angle.hpp>
#include <singc/aspects.hpp>
#include <singc/certify.hpp>
#include <singc/clearance.hpp>
#include <singc/components.hpp>
#include <singc/cuspidal.hpp>
#include <singc/model_sets.hpp>
#include <singc/path.hpp>
#include <singc/result_writer.hpp>
#include <singc/singular_set.hpp>
#include <singc/solver.hpp>
#include <singc/time_left.hpp>
#include <singc/written_value.hpp>

#include "model_library.hpp"

namespace py = pybind11;

namespace singc::python {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

int quantity_index(const Model& model, const std::string& name) {
  for (int q = 0; q < model.quantity_count; ++q)
    if (name == model.quantities[q].name) return q;
  std::vector<std::string> names;
  for (int q = 0; q < model.quantity_count; ++q) names.emplace_back(model.quantities[q].name);
  throw py::value_error("fix: the mechanism has no quantity '" + name +
                        "' (quantities: " + joined(names) + ")");
}

/// A fix's value: a number (radians for angles) or a string as --fix reads it ("30deg").
double fix_value(const Model& model, int q, const py::handle& value) {
  if (!py::isinstance<py::str>(value)) return value.cast<double>();
  const std::string text = value.cast<std::string>();
  const FixedValue fixed = read_fixed_value(text);
  if (fixed.degrees && model.quantities[q].kind != QuantityKind::angle)
    throw py::value_error(std::string("fix: ") + model.quantities[q].name +
                          " is a coordinate; degrees only apply to angles");
  if (!fixed.value) throw py::value_error("fix: '" + text + "' is not a number");
  return *fixed.value;
}

Binding binding_of(const Model& model, const py::dict& params, const py::dict& fix,
                   double epsilon) {
  Binding b;
  b.parameters.assign(model.parameter_defaults, model.parameter_defaults + model.parameter_count);
  b.epsilon = epsilon;
  for (const auto& [key, value] : params) {
    const std::string name = key.cast<std::string>();
    int p = 0;
    while (p < model.parameter_count && name != model.parameter_names[p]) ++p;
    if (p == model.parameter_count)
      throw py::value_error("params: the mechanism has no parameter '" + name + "'");
    b.parameters[std::size_t(p)] = value.cast<double>();
  }
  for (const auto& [key, value] : fix) {
    const int q = quantity_index(model, key.cast<std::string>());
    b.fixes[q] = fix_value(model, q, value);
  }
  return b;
}

/// What a search gives back: every box's reported intervals and types, and the run's counts.
struct Found {
  std::vector<std::vector<Interval>> boxes;
  std::vector<std::vector<std::string>> types;
  SolverStats stats;
  std::vector<int> aspects;     // of the set `aspects`: each box's region, -1 for none
  std::vector<char> certified;  // with certify: each box's certificate
};

/// The progress of a search running on a thread of its own, handed to Python by the thread
/// that waits for it (the only one that takes the GIL): each report, with the keys of the
/// solvers' --progress=json lines, is printed to sys.stderr (progress=True) or passed as a dict
/// to a callable.
class Progress {
 public:
  explicit Progress(py::object target) : target_(std::move(target)) {
    const bool flag = py::isinstance<py::bool_>(target_);
    print_ = flag && target_.cast<bool>();
    wanted_ = print_ || (!flag && !target_.is_none());
    if (wanted_ && !print_ && !PyCallable_Check(target_.ptr()))
      throw py::type_error("progress must be True, False or a callable taking a dict");
  }

  ProgressCallback for_search(const std::string& phase) {
    if (!wanted_) return {};
    return [this, phase](const SolverStats& s, std::size_t open) { add(phase, s, open); };
  }

  PhaseProgressCallback for_phases() {
    if (!wanted_) return {};
    return [this](const std::string& phase, const SolverStats& s, std::size_t open) {
      add(phase, s, open);
    };
  }

  /// With the GIL, after the search: a last report, of the whole run, and every report handed
  /// over.
  void finish(const std::string& phase, const SolverStats& s) {
    if (!wanted_) return;
    add(phase, s, 0);
    deliver();
  }

  /// With the GIL: hands the reports so far to Python; what the callable raises is raised here.
  void deliver() {
    std::vector<Report> reports;
    {
      const std::lock_guard lock(mutex_);
      reports.swap(reports_);
    }
    for (const Report& r : reports) {
      if (print_) {
        char text[300];
        std::snprintf(text, sizeof text,
                      "%s: %.1f %% explored, %zu solution boxes, %zu boxes processed, %.1f s\n",
                      r.phase.c_str(), 100.0 * r.explored, r.solution_boxes, r.boxes_processed,
                      r.seconds);
        py::module_::import("sys").attr("stderr").attr("write")(text);
        continue;
      }
      py::dict record;
      record["phase"] = r.phase;
      record["seconds"] = r.seconds;
      record["explored"] = r.explored;
      record["solution_boxes"] = r.solution_boxes;
      record["boxes_processed"] = r.boxes_processed;
      record["open"] = r.open;
      record["seconds_left"] = r.seconds_left ? py::cast(*r.seconds_left) : py::none();
      target_(record);
    }
  }

 private:
  // Plain values: Python objects are made only with the GIL, in deliver().
  struct Report {
    std::string phase;
    double seconds, explored;
    std::size_t solution_boxes, boxes_processed, open;
    std::optional<double> seconds_left;
  };

  void add(const std::string& phase, const SolverStats& s, std::size_t open) {
    const std::lock_guard lock(mutex_);
    const double explored = s.explored.value();
    time_left_.add(progress_stage(phase), s.seconds, explored);  // a new stage, a new estimate
    reports_.push_back({phase, s.seconds, explored, s.solution_boxes, s.boxes_processed, open,
                        time_left_.seconds_left()});
  }

  py::object target_;
  bool print_ = false, wanted_ = false;
  std::mutex mutex_;
  std::vector<Report> reports_;  // waiting for deliver()
  TimeLeft time_left_;
};

/// Runs `search` on a thread of its own; the calling thread waits without the GIL and checks
/// for signals, setting `stop` on Ctrl-C (KeyboardInterrupt is then cleared: the partial result
/// is the answer, marked incomplete), and hands the progress reports to Python. An exception of
/// the progress callable stops the search and is raised once it has ended.
void run_releasing_gil(const std::function<void()>& search, std::atomic<bool>& stop,
                       Progress& progress) {
  std::mutex mutex;
  std::condition_variable finished;
  bool done = false;
  std::exception_ptr failure, callback_failure;
  std::thread worker([&] {
    try {
      search();
    } catch (...) {
      failure = std::current_exception();
    }
    const std::lock_guard lock(mutex);
    done = true;
    finished.notify_one();
  });
  const auto deliver = [&] {
    if (callback_failure) return;
    try {
      progress.deliver();
    } catch (...) {
      callback_failure = std::current_exception();
      stop = true;
    }
  };
  {
    py::gil_scoped_release release;
    std::unique_lock lock(mutex);
    while (!finished.wait_for(lock, std::chrono::milliseconds(50), [&] { return done; })) {
      lock.unlock();
      {
        py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          PyErr_Clear();
          stop = true;
        }
        deliver();
      }
      lock.lock();
    }
  }
  worker.join();
  deliver();
  if (callback_failure) std::rethrow_exception(callback_failure);
  if (failure) std::rethrow_exception(failure);
}

class Mechanism {
 public:
  explicit Mechanism(CompiledMechanism compiled) : c_(std::move(compiled)) {}

  std::string name() const { return c_.model->name; }
  std::string file() const { return c_.file; }
  std::string equations() const { return c_.equations; }
  std::vector<std::string> sets() const { return set_names(*c_.model); }

  std::vector<std::pair<std::string, double>> parameters() const {
    std::vector<std::pair<std::string, double>> out;
    for (int p = 0; p < c_.model->parameter_count; ++p)
      out.emplace_back(c_.model->parameter_names[p], c_.model->parameter_defaults[p]);
    return out;
  }

  /// (name, "angle" or "coordinate", role, lo, hi) per quantity, at the default parameters.
  std::vector<py::tuple> quantities() const {
    const Model& m = *c_.model;
    std::vector<double> lo(std::size_t(m.quantity_count)), hi(lo.size());
    m.ranges(m.parameter_defaults, lo.data(), hi.data());
    std::vector<py::tuple> out;
    for (int q = 0; q < m.quantity_count; ++q)
      out.push_back(py::make_tuple(m.quantities[q].name, name_of(m.quantities[q].kind),
                                   name_of(m.quantities[q].role), lo[std::size_t(q)],
                                   hi[std::size_t(q)]));
    return out;
  }

  py::dict solve(const std::string& set, double sigma, const py::dict& params, const py::dict& fix,
                 double epsilon, int threads, double time_limit, const py::object& progress_target,
                 bool components, const std::string& aspects_of, bool certified,
                 double certified_sigma) const {
    const Model& model = *c_.model;
    if (!(sigma > 0)) throw py::value_error("sigma must be positive");
    if (!(epsilon >= 0)) throw py::value_error("epsilon must not be negative");
    if (threads < 1) throw py::value_error("threads must be at least 1");
    if (!(time_limit >= 0)) throw py::value_error("time_limit must not be negative");
    const SystemModel* system = find_system(model, set);
    if (system == nullptr && set == workspace_set) system = workspace_alias(model);
    const bool all = system == nullptr && set == all_set && singularity_models(model);
    const SystemModel* boundary = set == aspects_set ? chosen_boundary(model, aspects_of) : nullptr;
    if (!aspects_of.empty() && set != aspects_set)
      throw py::value_error("aspects_of applies to the set 'aspects' only");
    if (system == nullptr && !all && boundary == nullptr)
      throw py::value_error(missing_set_message(model, set));
    if (set == cusp_set && !fix.empty())
      throw py::value_error(
          "fix does not apply to the set cusp: it holds its first joint at 0 "
          "itself");
    if (certified && (all || boundary != nullptr))
      throw py::value_error("certify applies to the search of one set, not to " + set);
    if (certified_sigma > 0 && (all || boundary != nullptr))
      throw py::value_error("certified_sigma applies to the search of one set, not to " + set);
    if (certified_sigma > 0 && !(certified_sigma >= sigma))
      throw py::value_error("certified_sigma must be at least sigma");
    certified = certified || certified_sigma > 0;  // its wide boxes are there by their proofs
    const Binding binding = binding_of(model, params, fix, epsilon);
    std::atomic<bool> stop{false};
    SolverOptions options;
    options.sigma = sigma;
    options.certified_sigma = certified_sigma;
    options.threads = threads;
    options.time_limit = time_limit;
    options.stop = &stop;
    options.progress_interval = 0.5;
    Progress progress(progress_target);
    Found found;
    std::optional<ResultColumns> columns;
    try {
      if (all) {
        columns = search_all(model, binding, options, progress, stop, found);
      } else if (boundary != nullptr) {
        columns = search_aspects(model, *boundary, binding, options, progress, stop, found);
      } else {
        columns = search(model, *system, binding, options, progress, stop, set, certified, found);
      }
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());  // a binding the model refuses: bad parameters or fixes
    }
    progress.finish(set, found.stats);
    py::dict out = result(*columns, found, set, sigma, binding);
    if (certified)
      out["certified"] = std::vector<bool>(found.certified.begin(), found.certified.end());
    if (boundary != nullptr)
      out["components"] = found.aspects;
    else if (components)
      out["components"] = component_ids(model, found, sigma);
    return out;
  }

  /// The clearance of `at` (quantity -> value) from the boundary set `of` (default as for
  /// aspects): {"lower", "upper", "nearest": {quantity: value} or None, "over": [...],
  /// "complete"}.
  py::dict clearance(const py::dict& at, const std::vector<std::string>& over,
                     const std::string& of, double sigma, const py::dict& params,
                     const py::dict& fix, double epsilon, double time_limit) const {
    const Model& model = *c_.model;
    const SystemModel* boundary = chosen_boundary(model, of);
    if (boundary == nullptr) throw py::value_error(missing_set_message(model, "clearance"));
    if (!(sigma > 0)) throw py::value_error("sigma must be > 0");
    const Binding binding = binding_of(model, params, fix, epsilon);
    ClearanceQuery query;
    for (const auto& [key, value] : at) {
      const int q = quantity_index(model, key.cast<std::string>());
      query.at[q] = fix_value(model, q, value);
    }
    for (const std::string& name : over) query.over.push_back(quantity_index(model, name));
    SolverOptions options;
    options.sigma = sigma;
    options.time_limit = time_limit;
    ClearanceResult r;
    try {
      const QuadraticSystem cspace = bind(model, *find_system(model, "cspace"), binding);
      const QuadraticSystem walls = bind(model, *boundary, binding);
      py::gil_scoped_release release;
      r = singc::clearance(cspace, walls, query, options);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    py::dict out;
    out["lower"] = r.lower;
    out["upper"] = r.upper;
    py::list names;
    for (const int q : r.over) names.append(model.quantities[q].name);
    out["over"] = names;
    if (r.nearest.empty()) {
      out["nearest"] = py::none();
    } else {
      py::dict nearest;
      for (int q = 0; q < model.quantity_count; ++q)
        nearest[model.quantities[q].name] = r.nearest[std::size_t(q)];
      out["nearest"] = nearest;
    }
    out["complete"] = r.complete;
    return out;
  }

  /// A path from `from` to `to` (quantity -> value) avoiding the set `of`: {"outcome": "found",
  /// "apart" or "incomplete", "names", "waypoints" (a row per waypoint, a value per name),
  /// "from_region", "to_region", "proven_apart", "length", "boxes_crossed",
  /// "smallest_clearance"}.
  py::dict path(const py::dict& from, const py::dict& to, const std::string& of, double sigma,
                double keep_clear, const py::dict& params, const py::dict& fix, double epsilon,
                double time_limit, int threads) const {
    const Model& model = *c_.model;
    const SystemModel* boundary = chosen_boundary(model, of);
    if (boundary == nullptr) throw py::value_error(missing_set_message(model, "path"));
    if (!(sigma > 0)) throw py::value_error("sigma must be > 0");
    if (!(keep_clear >= 0)) throw py::value_error("clearance must be >= 0");
    const Binding binding = binding_of(model, params, fix, epsilon);
    PathQuery query;
    for (const auto& [key, value] : from) {
      const int q = quantity_index(model, key.cast<std::string>());
      query.from[q] = fix_value(model, q, value);
    }
    for (const auto& [key, value] : to) {
      const int q = quantity_index(model, key.cast<std::string>());
      query.to[q] = fix_value(model, q, value);
    }
    query.clearance = keep_clear;
    SolverOptions options;
    options.sigma = sigma;
    options.time_limit = time_limit;
    if (threads > 0) options.threads = threads;
    PathResult r;
    QuadraticSystem cspace;
    try {
      cspace = bind(model, *find_system(model, "cspace"), binding);
      const QuadraticSystem walls = bind(model, *boundary, binding);
      py::gil_scoped_release release;
      r = find_path(cspace, walls, query, options);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
    py::dict out;
    out["outcome"] = r.outcome == PathOutcome::found   ? "found"
                     : r.outcome == PathOutcome::apart ? "apart"
                                                       : "incomplete";
    add_waypoints(cspace, r.waypoints, "waypoints", out);
    out["from_region"] = r.from_region;
    out["to_region"] = r.to_region;
    out["proven_apart"] = r.proven_apart();
    out["length"] = r.length;
    out["boxes_crossed"] = r.boxes_crossed;
    out["smallest_clearance"] = r.smallest_clearance;
    return out;
  }

  /// Every configuration of `pose` (output coordinate -> value) with its aspect free of the
  /// set `of`: {"proven", "reason", "solutions": [{"configuration", "aspect", "det_sign",
  /// "certified"}]}.
  py::dict ik(const py::dict& pose, const std::string& of, double sigma, const py::dict& params,
              const py::dict& fix, double epsilon, double time_limit, int threads) const {
    const Model& model = *c_.model;
    std::map<int, double> values;
    for (const auto& [key, value] : pose) {
      const int q = quantity_index(model, key.cast<std::string>());
      values[q] = fix_value(model, q, value);
    }
    IkResult r;
    const QuadraticSystem cspace = run_on_aspects(
        "ik", of, sigma, params, fix, epsilon, time_limit, threads,
        [&](const QuadraticSystem& c, const QuadraticSystem& walls, const SolverOptions& o) {
          r = inverse_kinematics(c, walls, values, o);
        });
    py::list solutions;
    for (const IkSolution& s : r.solutions) {
      py::dict one;
      one["configuration"] = named(cspace, s.configuration);
      one["aspect"] = s.aspect;
      one["det_sign"] = s.sign;
      one["certified"] = s.certified;
      solutions.append(one);
    }
    py::dict out;
    out["proven"] = r.proven;
    out["reason"] = r.reason;
    out["solutions"] = solutions;
    out["complete"] = r.complete;
    return out;
  }

  /// A pose two of whose configurations share an aspect, among `poses` drawn from `seed`:
  /// {"cuspidal", "pose", "configurations", "aspect", "path" (a row per waypoint, as
  /// path()'s "waypoints", with "names"), "poses_tried", "poses_not_proven", "complete"}.
  py::dict cuspidal(std::size_t poses, std::uint64_t seed, const std::string& of, double sigma,
                    const py::dict& params, const py::dict& fix, double epsilon, double time_limit,
                    int threads) const {
    if (poses < 1) throw py::value_error("poses must be >= 1");
    CuspidalResult r;
    SolverOptions used;
    const QuadraticSystem cspace = run_on_aspects(
        "cuspidal", of, sigma, params, fix, epsilon, time_limit, threads,
        [&](const QuadraticSystem& c, const QuadraticSystem& walls, const SolverOptions& o) {
          r = find_cuspidal(c, walls, {poses, seed}, o);
          used = o;
        });
    py::dict out;
    // As the solvers' cuspidal: not after a stopped run, nor with a joint fixed.
    const SystemModel* set = find_system(*c_.model, cusp_set);
    if (set != nullptr && fix.empty() && (r.complete || r.cuspidal))
      out["cusp_points"] = cusp_points(
          cspace, bind(*c_.model, *set, binding_of(*c_.model, params, fix, epsilon)), used);
    out["cuspidal"] = r.cuspidal;
    py::dict pose;
    for (const auto& [q, v] : r.pose) pose[cspace.quantities[std::size_t(q)].name.c_str()] = v;
    out["pose"] = pose;
    py::list configurations;
    if (r.cuspidal)
      for (const std::vector<double>& c : r.configurations) configurations.append(named(cspace, c));
    out["configurations"] = configurations;
    out["aspect"] = r.aspect;
    add_waypoints(cspace, r.path.waypoints, "path", out);
    out["poses_tried"] = r.tried.size() + (r.cuspidal ? 1 : 0);
    out["poses_not_proven"] = r.unproven;
    out["complete"] = r.complete;
    return out;
  }

 private:
  /// The set `cusp` searched whole, with the GIL released: {"complete", "boxes"}, each box a
  /// dict of quantity name -> (lo, hi).
  static py::dict cusp_points(const QuadraticSystem& cspace, const QuadraticSystem& cusp,
                              const SolverOptions& options) {
    CuspPoints found;
    {
      py::gil_scoped_release release;
      found = find_cusp_points(cusp, options);
    }
    py::list boxes;
    for (const std::vector<Interval>& box : found.boxes) {
      py::dict sides;
      for (std::size_t q = 0; q < box.size(); ++q)
        sides[cspace.quantities[q].name.c_str()] = py::make_tuple(box[q].lo, box[q].hi);
      boxes.append(sides);
    }
    py::dict out;
    out["complete"] = found.complete;
    out["boxes"] = boxes;
    return out;
  }

  /// out["names"], the free quantities, and out[key], a row of their values per waypoint.
  static void add_waypoints(const QuadraticSystem& cspace,
                            const std::vector<std::vector<double>>& waypoints, const char* key,
                            py::dict& out) {
    py::list names, rows;
    for (const SystemQuantity& q : cspace.quantities)
      if (!q.fixed) names.append(q.name);
    for (const std::vector<double>& w : waypoints) {
      py::list row;
      for (std::size_t q = 0; q < w.size(); ++q)
        if (!cspace.quantities[q].fixed) row.append(w[q]);
      rows.append(row);
    }
    out["names"] = names;
    out[key] = rows;
  }

  /// A configuration's free quantities by name.
  static py::dict named(const QuadraticSystem& cspace, const std::vector<double>& values) {
    py::dict out;
    for (std::size_t q = 0; q < values.size(); ++q)
      if (!cspace.quantities[q].fixed) out[cspace.quantities[q].name.c_str()] = values[q];
    return out;
  }

  /// Binds the C-space and the boundary `of` and runs `body` on them with the GIL released;
  /// the bound C-space, for naming the results. ValueError for bad options and refusals.
  template <class Body>
  QuadraticSystem run_on_aspects(const std::string& set, const std::string& of, double sigma,
                                 const py::dict& params, const py::dict& fix, double epsilon,
                                 double time_limit, int threads, const Body& body) const {
    const Model& model = *c_.model;
    const SystemModel* boundary = chosen_boundary(model, of);
    if (boundary == nullptr) throw py::value_error(missing_set_message(model, set));
    if (!(sigma > 0)) throw py::value_error("sigma must be > 0");
    const Binding binding = binding_of(model, params, fix, epsilon);
    SolverOptions options;
    options.sigma = sigma;
    options.time_limit = time_limit;
    if (threads > 0) options.threads = threads;
    try {
      QuadraticSystem cspace = bind(model, *find_system(model, "cspace"), binding);
      const QuadraticSystem walls = bind(model, *boundary, binding);
      py::gil_scoped_release release;
      body(cspace, walls, options);
      return cspace;
    } catch (const std::invalid_argument& e) {
      throw py::value_error(e.what());
    }
  }

  /// The boundary of `aspects`: aspects_of, or the model's default; nullptr when the model
  /// has no aspects. Throws ValueError for a set that cannot bound them.
  static const SystemModel* chosen_boundary(const Model& model, const std::string& aspects_of) {
    const SystemModel* boundary = default_aspect_boundary(model);
    if (boundary == nullptr || aspects_of.empty()) return boundary;
    const SystemModel* chosen = aspect_boundary(model, aspects_of);
    if (chosen == nullptr)
      throw py::value_error("aspects_of='" + aspects_of + "': not a singularity set of " +
                            model.name + " (choose from " + joined(aspect_boundary_names(model)) +
                            ")");
    return chosen;
  }

  ResultColumns search_aspects(const Model& model, const SystemModel& boundary_kernels,
                               const Binding& binding, const SolverOptions& options,
                               Progress& progress, std::atomic<bool>& stop, Found& found) const {
    const QuadraticSystem cspace = bind(model, *find_system(model, "cspace"), binding);
    const QuadraticSystem boundary = bind(model, boundary_kernels, binding);
    ResultColumns columns(configuration_system(cspace), false);
    run_releasing_gil(
        [&] {
          const AspectStats stats = aspects(
              cspace, boundary, options,
              [&](const AspectBox& box) {
                found.boxes.push_back(columns.intervals(box.configuration));
                found.types.push_back({aspect_type(box.status, boundary.set)});
                found.aspects.push_back(box.aspect);
              },
              progress.for_phases());
          found.stats = stats.total();
        },
        stop, progress);
    return columns;
  }

  ResultColumns search(const Model& model, const SystemModel& kernels, const Binding& binding,
                       const SolverOptions& options, Progress& progress, std::atomic<bool>& stop,
                       const std::string& set, bool with_certificates, Found& found) const {
    const QuadraticSystem system = bind(model, kernels, binding);
    ResultColumns columns(system, false);
    std::mutex mutex;
    run_releasing_gil(
        [&] {
          found.stats = singc::solve(
              system, options,
              [&](const Box& box) {
                const bool certified = with_certificates && certified_in_set(system, box);
                const std::lock_guard lock(mutex);
                found.boxes.push_back(columns.intervals(box));
                found.types.push_back({set});
                if (with_certificates) found.certified.push_back(certified);
              },
              progress.for_search(set));
        },
        stop, progress);
    return columns;
  }

  ResultColumns search_all(const Model& model, const Binding& binding, const SolverOptions& options,
                           Progress& progress, std::atomic<bool>& stop, Found& found) const {
    std::vector<QuadraticSystem> systems;
    systems.reserve(singularity_types.size());
    SingularitySystems pointers{};
    for (std::size_t t = 0; t < singularity_types.size(); ++t) {
      systems.push_back(bind(model, *find_system(model, singularity_types[t]), binding));
      pointers[t] = &systems.back();
    }
    std::optional<QuadraticSystem> workspace;
    if (const SystemModel* w = find_system(model, workspace_set))
      workspace = bind(model, *w, binding);
    ResultColumns columns(configuration_system(systems.front()), false);
    run_releasing_gil(
        [&] {
          const SingularityStats stats = singular_configurations(
              pointers, options,
              [&](const LabelledBox& box) {
                found.boxes.push_back(columns.intervals(box.configuration));
                found.types.push_back(box.types);
              },
              progress.for_phases(), workspace ? &*workspace : nullptr);
          found.stats = stats.total();
          found.stats.seconds = stats.seconds;
          found.stats.complete = stats.complete;
        },
        stop, progress);
    return columns;
  }

  /// Each box's connected component, as a solver's --components numbers them.
  static std::vector<int> component_ids(const Model& model, const Found& found, double sigma) {
    std::vector<bool> angle;
    for (int q = 0; q < model.quantity_count; ++q)
      angle.push_back(model.quantities[q].kind == QuantityKind::angle);
    std::vector<std::vector<Interval>> sides;
    for (const auto& box : found.boxes) sides.emplace_back(box.begin(), box.begin() + angle.size());
    return connected_components(sides, angle, component_tolerance(sigma));
  }

  py::dict result(const ResultColumns& columns, const Found& found, const std::string& set,
                  double sigma, const Binding& binding) const {
    const Model& model = *c_.model;
    const auto n = py::ssize_t(found.boxes.size()), k = py::ssize_t(columns.names().size());
    py::array_t<double> lo({n, k}), hi({n, k});
    auto l = lo.mutable_unchecked<2>();
    auto h = hi.mutable_unchecked<2>();
    for (py::ssize_t i = 0; i < n; ++i)
      for (py::ssize_t j = 0; j < k; ++j) {
        l(i, j) = found.boxes[std::size_t(i)][std::size_t(j)].lo;
        h(i, j) = found.boxes[std::size_t(i)][std::size_t(j)].hi;
      }
    py::list types;
    for (const auto& t : found.types) types.append(py::tuple(py::cast(t)));
    py::dict summary;
    summary["boxes"] = found.boxes.size();
    summary["processed"] = found.stats.boxes_processed;
    summary["lps"] = found.stats.lps_solved;
    summary["seconds"] = found.stats.seconds;
    summary["explored"] = found.stats.explored.value();
    py::dict parameters, fixed;
    for (int p = 0; p < model.parameter_count; ++p)
      parameters[model.parameter_names[p]] = binding.parameters[std::size_t(p)];
    for (const auto& [q, value] : binding.fixes) fixed[model.quantities[q].name] = value;
    py::dict out;
    out["mechanism"] = std::string(model.name);
    out["set"] = set;
    out["sigma"] = sigma;
    out["names"] = columns.names();
    out["lo"] = lo;
    out["hi"] = hi;
    out["types"] = types;
    out["complete"] = found.stats.complete;
    out["summary"] = summary;
    out["parameters"] = parameters;
    out["fixed"] = fixed;
    return out;
  }

  CompiledMechanism c_;
};

}  // namespace
}  // namespace singc::python

PYBIND11_MODULE(_singc, m) {
  using namespace singc::python;
  m.doc() = "singc's compiler and runtime in the process; use the singc package, not this.";
  // The package's CompileError (singc/__init__.py), raised with the diagnostic's parts; looked
  // up when raised, so that no Python object outlives the interpreter in a static.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const singc::CompileError& e) {
      const py::object type = py::module_::import("singc").attr("CompileError");
      const auto& at = e.location();
      PyErr_SetObject(type.ptr(), type(at.file, at.line, at.column, e.message(), e.what()).ptr());
    } catch (const singc::FixError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  py::class_<Mechanism>(m, "Mechanism")
      .def_property_readonly("name", &Mechanism::name)
      .def_property_readonly("file", &Mechanism::file)
      .def_property_readonly("sets", &Mechanism::sets)
      .def_property_readonly("parameter_list", &Mechanism::parameters)
      .def_property_readonly("quantity_list", &Mechanism::quantities)
      .def("equations", &Mechanism::equations)
      .def("solve", &Mechanism::solve, py::arg("set"), py::arg("sigma"), py::arg("params"),
           py::arg("fix"), py::arg("epsilon"), py::arg("threads"), py::arg("time_limit"),
           py::arg("progress"), py::arg("components"), py::arg("aspects_of"), py::arg("certify"),
           py::arg("certified_sigma"))
      .def("clearance", &Mechanism::clearance, py::arg("at"), py::arg("over"), py::arg("of"),
           py::arg("sigma"), py::arg("params"), py::arg("fix"), py::arg("epsilon"),
           py::arg("time_limit"))
      .def("path", &Mechanism::path, py::arg("frm"), py::arg("to"), py::arg("of"), py::arg("sigma"),
           py::arg("clearance"), py::arg("params"), py::arg("fix"), py::arg("epsilon"),
           py::arg("time_limit"), py::arg("threads"))
      .def("ik", &Mechanism::ik, py::arg("pose"), py::arg("of"), py::arg("sigma"),
           py::arg("params"), py::arg("fix"), py::arg("epsilon"), py::arg("time_limit"),
           py::arg("threads"))
      .def("cuspidal", &Mechanism::cuspidal, py::arg("poses"), py::arg("seed"), py::arg("of"),
           py::arg("sigma"), py::arg("params"), py::arg("fix"), py::arg("epsilon"),
           py::arg("time_limit"), py::arg("threads"));
  m.def("format_number", &singc::format_number,
        "the shortest text of a float that reads back as it, as the solvers' CSV writes it");
  m.def(
      "compile",
      [](const std::string& path, const std::vector<std::tuple<std::string, double, bool>>& fixes,
         bool cache, const std::optional<singc::UrdfChain>& chain, bool frame_variables,
         const std::string& package_dir, const std::string& module_file) {
        std::vector<singc::Fix> f;
        for (const auto& [name, value, degrees] : fixes) f.push_back({name, value, degrees});
        const singc::LinkFrames frames =
            frame_variables ? singc::LinkFrames::variables : singc::LinkFrames::composed;
        return Mechanism(
            compile_and_load(path, f, chain, frames, cache, {package_dir, module_file}));
      },
      py::arg("path"), py::arg("fixes"), py::arg("cache"), py::arg("chain"),
      py::arg("frame_variables"), py::arg("package_dir"), py::arg("module_file"));
  py::class_<singc::UrdfChain>(m, "UrdfChain")
      .def(py::init([](std::string tip, std::string root, std::vector<std::string> outputs) {
             return singc::UrdfChain{std::move(tip), std::move(root), std::move(outputs)};
           }),
           py::arg("tip"), py::arg("root"), py::arg("outputs"));
}
