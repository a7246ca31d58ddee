// The command line of a generated solver, parsed with CLI11. Numbers are read as text and
// converted here, so that every mistake gets a message naming the option and the value.
#include "cli/cli_options.hpp"

#include <singc/written_value.hpp>

#include <algorithm>
#include <cmath>
#include <thread>

#include <CLI/CLI.hpp>

#include <unistd.h>

#include <cctype>
#include <cmath>
#include <ostream>

namespace singc::detail {
namespace {

/// The raw text of every option, before validation.
struct RawOptions {
  std::string set;
  std::string sigma = "0.1";
  std::string rho = "0.5";
  std::string epsilon = "1e-4";
  std::string threads;  // empty: every core
  std::string time_limit;
  std::string max_boxes;
  std::vector<std::string> params;
  std::vector<std::string> fixes;
  std::string out;
  std::string format;
  std::string checkpoint;
  std::string checkpoint_interval = "60";
  std::string resume;
  std::string aspects_of;
  std::vector<std::string> at, over, from, to;
  std::string keep_clear;
  std::string of;
  std::string poses, seed;
  bool all_variables = false;
  bool components = false;
  bool certify = false;
  bool refine = true;
  bool propagation = true;
  std::string refine_from;
  std::string certified_sigma;
  std::string progress;  // "" when absent, "auto" when given without a mode
  std::string progress_interval;
  bool generic = false;
};

std::string join(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text += (text.empty() ? "" : ", ") + item;
  return text;
}

ProgressMode progress_mode(const std::string& requested, bool terminal) {
  if (requested.empty()) return terminal ? ProgressMode::bar : ProgressMode::none;
  if (requested == "auto") return terminal ? ProgressMode::bar : ProgressMode::lines;
  if (requested == "bar") return ProgressMode::bar;
  if (requested == "lines") return ProgressMode::lines;
  if (requested == "json") return ProgressMode::json;
  if (requested == "none") return ProgressMode::none;
  throw UsageError("--progress=" + requested + ": not one of bar, lines, json, none");
}

std::vector<std::string> parameter_names(const Model& model) {
  return {model.parameter_names, model.parameter_names + model.parameter_count};
}

std::vector<std::string> quantity_names(const Model& model) {
  std::vector<std::string> names;
  for (int q = 0; q < model.quantity_count; ++q) names.push_back(model.quantities[q].name);
  return names;
}

double number_option(const std::string& option, const std::string& text) {
  const std::optional<double> value = read_number(text);
  if (!value) throw UsageError(option + " " + text + ": '" + text + "' is not a number");
  return *value;
}

/// A number of seconds between two events (checkpoints, progress lines): above 0.
double interval_option(const std::string& option, const std::string& text) {
  const double seconds = number_option(option, text);
  if (!(seconds > 0.0))
    throw UsageError(option + " " + text + ": the interval must be > 0 seconds");
  return seconds;
}

/// Splits "NAME=VALUE" of `option`; throws when there is no '='.
std::pair<std::string, std::string> name_value(const std::string& option, const std::string& arg) {
  const std::size_t eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw UsageError(option + " " + arg + ": expected NAME=VALUE");
  }
  return {arg.substr(0, eq), arg.substr(eq + 1)};
}

/// Whether the model has a pose for `ik` and `cuspidal`: output coordinates, or a link's frame
/// (singc --frames variables; cuspidal.cpp checks the rest).
bool has_pose(const Model& model) {
  for (int q = 0; q < model.quantity_count; ++q) {
    const Quantity& quantity = model.quantities[q];
    const std::string_view name = quantity.name;
    const bool frame =
        quantity.role == Role::passive && name.size() > 4 && name.substr(name.size() - 4) == ".r11";
    if (quantity.kind == QuantityKind::coordinate && (quantity.role == Role::output || frame))
      return true;
  }
  return false;
}

std::string help_footer(const Model& model) {
  std::vector<std::pair<std::string, std::string>> sets;
  for (int s = 0; s < model.system_count; ++s) {
    const char* description = model.systems[s].description;
    sets.emplace_back(model.systems[s].name, description == nullptr ? "" : description);
  }
  if (workspace_alias(model) != nullptr)
    sets.emplace_back(workspace_set, "workspace boundary: without joint limits, the IO set");
  if (singularity_models(model)) {
    std::string types;
    for (std::string_view type : singularity_types) {
      types += (types.empty() ? "" : ", ") + std::string(type);
    }
    sets.emplace_back(all_set,
                      "the singular configurations (forward and inverse boxes, those closer "
                      "than 2 sigma joined), each labelled with every type that has a solution "
                      "in it: " +
                          types +
                          (find_system(model, workspace_set) != nullptr ? ", and workspace" : ""));
  }
  if (const SystemModel* boundary = default_aspect_boundary(model)) {
    sets.emplace_back(aspects_set, std::string("the regions of the C-space free of ") +
                                       boundary->name +
                                       " singularities (--aspects-of), numbered: each C-space "
                                       "box with its region, or -1 where the set may pass");
    sets.emplace_back(clearance_set, std::string("the distance from --at to the nearest ") +
                                         boundary->name +
                                         " singularity (--of), proven within sigma, and that "
                                         "configuration (a C-space that is a graph over its "
                                         "free quantities)");
    sets.emplace_back(path_set, std::string("a path of configurations from --from to --to through "
                                            "boxes proven free of ") +
                                    boundary->name +
                                    " singularities (--of), or exit 4 and the regions apart");
    if (has_pose(model)) {
      sets.emplace_back(ik_set, std::string("every configuration of the pose --at (the output "
                                            "coordinates, or the tool's frame), proven, each with "
                                            "its aspect free of ") +
                                    boundary->name + " singularities (--of)");
      sets.emplace_back(cuspidal_set,
                        std::string("a pose two of whose configurations share an aspect free "
                                    "of ") +
                            boundary->name +
                            " singularities (--of), with a path between them: the robot is "
                            "cuspidal (exit 0); exit 5 with no witness in --poses poses");
    }
  }
  std::size_t width = 0;
  for (const auto& [name, description] : sets) width = std::max(width, name.size());
  std::string text = "Sets:\n";
  for (const auto& [name, description] : sets) {
    text += "  " + name + std::string(width + 2 - name.size(), ' ') + description + "\n";
  }
  text += "Parameters (default):";
  if (model.parameter_count == 0) text += " none";
  for (int p = 0; p < model.parameter_count; ++p) {
    text += std::string(p == 0 ? " " : ", ") + model.parameter_names[p] + " (" +
            format_number(model.parameter_defaults[p]) + ")";
  }
  text += "\nQuantities:";
  for (int q = 0; q < model.quantity_count; ++q) {
    const Quantity& quantity = model.quantities[q];
    text += std::string(q == 0 ? " " : ", ") + quantity.name +
            (quantity.kind == QuantityKind::angle ? " (angle)" : " (coordinate)");
  }
  return text;
}

void define_options(CLI::App& app, RawOptions& raw) {
  app.add_option("SET", raw.set, "the set to compute (see Sets below)")->required();
  app.add_option("--sigma", raw.sigma, "solution box size: boxes narrower than S are output")
      ->type_name("S")
      ->default_str(raw.sigma);
  app.add_option("--rho", raw.rho, "shrink again while the box side falls to R times or less")
      ->type_name("R")
      ->default_str(raw.rho);
  app.add_option("--epsilon", raw.epsilon,
                 "threshold E of the ||w||^2 >= E inequalities of RI, RO, II, IO and cusp")
      ->type_name("E")
      ->default_str(raw.epsilon);
  app.add_option("--threads", raw.threads,
                 "worker threads of the search (default: every core of the machine)")
      ->type_name("N");
  app.add_option("--time-limit", raw.time_limit,
                 "stop after S seconds with the boxes found so far (exit code 3: incomplete)")
      ->type_name("S");
  app.add_option("--max-boxes", raw.max_boxes,
                 "stop after processing N boxes in a search (exit code 3: incomplete)")
      ->type_name("N");
  app.add_option("--param", raw.params, "set a parameter, e.g. --param L1=2 (repeatable)")
      ->type_name("NAME=V")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--fix", raw.fixes,
                 "fix a quantity, angles in radians or with a deg suffix, e.g. --fix tA=30deg")
      ->type_name("NAME=V")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  app.add_option("--out", raw.out, "write the boxes to FILE instead of standard output")
      ->type_name("FILE");
  app.add_option("--format", raw.format, "csv or json (default: from the --out extension, csv)")
      ->type_name("F");
  app.add_option("--checkpoint", raw.checkpoint,
                 "save the open boxes to FILE every --checkpoint-interval seconds and when "
                 "stopped early, the solution boxes to FILE.solutions as they are found (one "
                 "set, not all)")
      ->type_name("FILE");
  app.add_option("--checkpoint-interval", raw.checkpoint_interval,
                 "seconds between checkpoints (default 60)")
      ->type_name("S");
  app.add_option("--resume", raw.resume,
                 "continue the run saved in FILE by --checkpoint (same SET and options)")
      ->type_name("FILE");
  app.add_option("--aspects-of", raw.aspects_of,
                 "for aspects: the set whose singularities bound them (default: forward for a "
                 "mechanism with passive joints, inverse for one without)")
      ->type_name("SET");
  app.add_option("--at", raw.at,
                 "for clearance: the configuration, NAME=V,... (angles in radians or with a deg "
                 "suffix); for ik: the pose, a value of each output coordinate")
      ->type_name("NAME=V,...")
      ->delimiter(',');
  app.add_option("--over", raw.over,
                 "for clearance: the quantities the distance is measured over, NAME,... "
                 "(default: the free inputs; the others move freely)")
      ->type_name("NAME,...")
      ->delimiter(',');
  app.add_option("--of", raw.of,
                 "for clearance and path: the singularity set to measure to or avoid (default "
                 "as --aspects-of)")
      ->type_name("SET");
  app.add_option("--from", raw.from,
                 "for path: the start, NAME=V,... (the C-space's free quantities, or others "
                 "that fix it, found by Newton's method; angles in radians or with a deg suffix)")
      ->type_name("NAME=V,...")
      ->delimiter(',');
  app.add_option("--to", raw.to, "for path: the end, NAME=V,... (as --from)")
      ->type_name("NAME=V,...")
      ->delimiter(',');
  app.add_option("--clearance", raw.keep_clear,
                 "for path: keep every box of the path at least D from every box the set may "
                 "cross (Euclidean over the free quantities, radians)")
      ->type_name("D");
  app.add_option("--poses", raw.poses,
                 "for cuspidal: the poses to try at most, each from random joint values "
                 "(default 100)")
      ->type_name("N");
  app.add_option("--seed", raw.seed,
                 "for cuspidal: the seed of the random joint values (default 1)")
      ->type_name("K");
  app.add_flag("--all-variables", raw.all_variables, "also report every solver variable");
  app.add_flag("--components", raw.components,
               "number the connected components of the boxes (those that touch): a component "
               "column last in CSV, a component per box and a components list in JSON");
  app.add_flag("--certify", raw.certify,
               "prove which solution boxes hold one smooth sheet of the set (a parametric "
               "Krawczyk test): a certified column after types in CSV, \"certified\" per box in "
               "JSON, the count in the summary (one set's search, not all or aspects)");
  app.add_flag("--refine-certified,!--no-refine", raw.refine,
               "refine the boxes certify() proves without LPs (bisect the parameters, contract "
               "the rest with the certificate's Krawczyk operator), the default; --no-refine "
               "searches every box with LPs down to sigma");
  app.add_flag("!--no-propagation", raw.propagation,
               "skip the constraint propagation (HC4) before each LP pass, on by default");
  app.add_option("--certified-sigma", raw.certified_sigma,
                 "keep a box narrower than S2 (and wider than --sigma) that certify() proves as "
                 "it is: smooth parts of a set paved at S2, the rest at sigma; implies --certify "
                 "(one set's search)")
      ->type_name("S2");
  app.add_option("--refine-from", raw.refine_from,
                 "try certificates and refine boxes up to F sigma wide "
                 "(default 32)")
      ->type_name("F");
  app.add_flag("--progress{auto}", raw.progress,
               "--progress[=MODE]: report progress on stderr, MODE bar (a line redrawn in "
               "place, the default on a terminal), lines, json (one object per line) or none; "
               "without MODE a bar on a terminal, lines otherwise")
      ->type_name("");
  app.add_option("--progress-interval", raw.progress_interval,
                 "seconds between the lines of --progress=lines or json (default 2)")
      ->type_name("S");
  app.add_flag("--generic", raw.generic,
               "evaluate the system from its tables instead of the generated kernels (the "
               "oracle; same boxes, for measuring what specialisation buys)");
}

/// Chooses the SET: one of the model's systems, or `all`.
void choose_set(const Model& model, const std::string& name, CliOptions& out) {
  if (const SystemModel* system = find_system(model, name)) {
    out.system = system;
    return;
  }
  if (name == all_set) {
    const auto systems = singularity_models(model);
    if (!systems) {
      std::string missing;
      for (std::string_view type : singularity_types) {
        if (find_system(model, type) == nullptr) {
          missing += (missing.empty() ? "" : ", ") + std::string(type);
        }
      }
      throw UsageError(
          "the set 'all' needs the systems of every singularity type; the "
          "mechanism lacks " +
          missing + " (sets: " + join(set_names(model)) + ")");
    }
    out.singularity_systems = *systems;
    out.workspace_system = find_system(model, workspace_set);
    return;
  }
  const bool on_aspects = name == aspects_set || name == clearance_set || name == path_set ||
                          name == ik_set || name == cuspidal_set;
  if (on_aspects && default_aspect_boundary(model) != nullptr) {
    out.aspects_cspace = find_system(model, "cspace");
    out.aspect_boundary = default_aspect_boundary(model);
    out.clearance = name == clearance_set;
    out.path = name == path_set;
    out.ik = name == ik_set;
    out.cuspidal = name == cuspidal_set;
    return;
  }
  if (const SystemModel* io = workspace_alias(model); io != nullptr && name == workspace_set) {
    out.system = io;
    return;
  }
  throw UsageError(missing_set_message(model, name));
}

/// --aspects-of SET (for `aspects`) or --of SET (for `clearance`): a system of the model, not
/// the C-space itself.
void choose_aspect_boundary(const Model& model, const std::string& option, const std::string& name,
                            CliOptions& out) {
  const bool on_others = out.clearance || out.path || out.ik || out.cuspidal;
  const bool applies = option == "--of" ? on_others : out.aspects_cspace != nullptr && !on_others;
  if (!applies)
    throw UsageError(option + " " + name + ": it applies to the set" +
                     (option == "--of" ? "s clearance, path, ik and cuspidal" : " aspects") +
                     " only");
  const SystemModel* boundary = aspect_boundary(model, name);
  if (boundary == nullptr)
    throw UsageError(option + " " + name + ": not a singularity set of " + model.name +
                     " (choose from " + join(aspect_boundary_names(model)) + ")");
  out.aspect_boundary = boundary;
}

void apply_params(const Model& model, const std::vector<std::string>& args, CliOptions& out) {
  out.binding.parameters.assign(model.parameter_defaults,
                                model.parameter_defaults + model.parameter_count);
  std::vector<bool> given(static_cast<std::size_t>(model.parameter_count), false);
  for (const std::string& arg : args) {
    const auto [name, text] = name_value("--param", arg);
    int index = -1;
    for (int p = 0; p < model.parameter_count; ++p) {
      if (name == model.parameter_names[p]) index = p;
    }
    if (index < 0) {
      const std::string known = model.parameter_count == 0
                                    ? "it has none"
                                    : "parameters: " + join(parameter_names(model));
      throw UsageError("--param " + arg + ": the mechanism has no parameter '" + name + "' (" +
                       known + ")");
    }
    if (given[static_cast<std::size_t>(index)]) {
      throw UsageError("--param " + arg + ": parameter '" + name + "' is given twice");
    }
    given[static_cast<std::size_t>(index)] = true;
    const std::optional<double> value = read_number(text);
    if (!value) throw UsageError("--param " + arg + ": '" + text + "' is not a number");
    out.binding.parameters[static_cast<std::size_t>(index)] = *value;
  }
  for (int p = 0; p < model.parameter_count; ++p) {
    out.info.parameters.emplace_back(model.parameter_names[p],
                                     out.binding.parameters[static_cast<std::size_t>(p)]);
  }
}

/// A --fix value: a number, for angles optionally with a "deg" suffix.
double fix_value(const std::string& option, const std::string& arg, const Quantity& quantity,
                 const std::string& text) {
  const FixedValue fixed = read_fixed_value(text);
  if (fixed.degrees && quantity.kind != QuantityKind::angle) {
    throw UsageError(option + " " + arg + ": '" + quantity.name +
                     "' is a coordinate; degrees only apply to angles");
  }
  if (!fixed.value) {
    throw UsageError(option + " " + arg + ": '" + std::string(fixed.number) + "' is not a number");
  }
  return *fixed.value;
}

/// The index of the quantity NAME of an option's argument ARG.
int quantity_index(const Model& model, const std::string& option, const std::string& arg,
                   const std::string& name) {
  for (int q = 0; q < model.quantity_count; ++q)
    if (name == model.quantities[q].name) return q;
  throw UsageError(option + " " + arg + ": the mechanism has no quantity '" + name +
                   "' (quantities: " + join(quantity_names(model)) + ")");
}

/// A configuration NAME=V,... of `option`: a value per quantity index.
std::map<int, double> configuration_option(const Model& model, const std::string& option,
                                           const std::vector<std::string>& args) {
  std::map<int, double> values;
  for (const std::string& arg : args) {
    const auto [name, text] = name_value(option, arg);
    const int q = quantity_index(model, option, arg, name);
    if (!values.emplace(q, fix_value(option, arg, model.quantities[q], text)).second)
      throw UsageError(option + " " + arg + ": quantity '" + name + "' is given twice");
  }
  return values;
}

/// --at NAME=V,... and --over NAME,... of `clearance`, --at of `ik`.
void apply_clearance(const Model& model, const RawOptions& raw, CliOptions& out) {
  if (out.ik) {
    if (!raw.over.empty()) throw UsageError("--over applies to the set clearance only");
    if (raw.at.empty())
      throw UsageError("ik needs the pose: --at NAME=V,... (a value of each output coordinate)");
    out.ik_pose = configuration_option(model, "--at", raw.at);
    return;
  }
  if (!out.clearance) {
    if (!raw.at.empty() || !raw.over.empty())
      throw UsageError("--at applies to the sets clearance and ik, --over to clearance only");
    return;
  }
  if (raw.at.empty()) throw UsageError("clearance needs the configuration: --at NAME=V,...");
  out.clearance_query.at = configuration_option(model, "--at", raw.at);
  for (const std::string& name : raw.over)
    out.clearance_query.over.push_back(quantity_index(model, "--over", name, name));
}

/// --poses N and --seed K of `cuspidal`.
void apply_cuspidal(const RawOptions& raw, CliOptions& out) {
  if (!out.cuspidal) {
    if (!raw.poses.empty() || !raw.seed.empty())
      throw UsageError("--poses and --seed apply to the set cuspidal only");
    return;
  }
  const auto whole = [](const std::string& option, const std::string& text, double least) {
    const double n = number_option(option, text);
    if (!(n >= least && n <= 1e15 && n == std::floor(n)))
      throw UsageError(option + " " + text +
                       ": it must be a whole number >= " + std::to_string(int(least)));
    return n;
  };
  if (!raw.poses.empty()) out.cuspidal_query.poses = std::size_t(whole("--poses", raw.poses, 1));
  if (!raw.seed.empty()) out.cuspidal_query.seed = std::uint64_t(whole("--seed", raw.seed, 0));
}

/// --from, --to and --clearance of `path`.
void apply_path(const Model& model, const RawOptions& raw, CliOptions& out) {
  if (!out.path) {
    if (!raw.from.empty() || !raw.to.empty() || !raw.keep_clear.empty())
      throw UsageError("--from, --to and --clearance apply to the set path only");
    return;
  }
  if (raw.from.empty() || raw.to.empty())
    throw UsageError("path needs both ends: --from NAME=V,... --to NAME=V,...");
  out.path_query.from = configuration_option(model, "--from", raw.from);
  out.path_query.to = configuration_option(model, "--to", raw.to);
  if (!raw.keep_clear.empty()) {
    const double d = number_option("--clearance", raw.keep_clear);
    if (!(d >= 0.0 && std::isfinite(d)))
      throw UsageError("--clearance " + raw.keep_clear + ": the distance must be >= 0");
    out.path_query.clearance = d;
  }
}

void apply_fixes(const Model& model, const std::vector<std::string>& args, CliOptions& out) {
  for (const std::string& arg : args) {
    const auto [name, text] = name_value("--fix", arg);
    const int index = quantity_index(model, "--fix", arg, name);
    if (out.binding.fixes.count(index) != 0) {
      throw UsageError("--fix " + arg + ": quantity '" + name + "' is fixed twice");
    }
    const double value = fix_value("--fix", arg, model.quantities[index], text);
    out.binding.fixes[index] = value;
    out.info.fixed.emplace_back(name, value);
  }
}

ResultFormat choose_format(const RawOptions& raw) {
  if (raw.format == "csv") return ResultFormat::csv;
  if (raw.format == "json") return ResultFormat::json;
  if (!raw.format.empty()) {
    throw UsageError("--format " + raw.format + ": unknown format (formats: csv, json)");
  }
  return raw.out.ends_with(".json") ? ResultFormat::json : ResultFormat::csv;
}

/// CLI11's messages start with a capital and may span lines; ours are one lower-case line.
std::string one_line(std::string text) {
  for (char& c : text) {
    if (c == '\n') c = ' ';
  }
  while (!text.empty() && text.back() == ' ') text.pop_back();
  // Lower-case a capitalised first word ("The ..."), not a name in capitals ("SET ...").
  if (text.size() > 1 && std::islower(static_cast<unsigned char>(text[1]))) {
    text[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(text[0])));
  }
  return text;
}

/// --threads N, at least 1; by default every core (hardware_concurrency, 1 if unknown).
int thread_count(const std::string& text) {
  if (text.empty()) return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const double n = number_option("--threads", text);
  if (!(n >= 1.0 && n <= 1024.0 && n == std::floor(n))) {
    throw UsageError("--threads " + text +
                     ": the number of threads must be a whole number from 1 "
                     "to 1024");
  }
  return static_cast<int>(n);
}

CliOptions validate(const Model& model, const RawOptions& raw) {
  CliOptions out;
  choose_set(model, raw.set, out);
  out.solver.sigma = number_option("--sigma", raw.sigma);
  if (!(out.solver.sigma > 0.0)) throw UsageError("--sigma " + raw.sigma + ": sigma must be > 0");
  out.solver.rho = number_option("--rho", raw.rho);
  if (!(out.solver.rho > 0.0 && out.solver.rho <= 1.0)) {
    throw UsageError("--rho " + raw.rho + ": rho must be in (0, 1]");
  }
  out.binding.epsilon = number_option("--epsilon", raw.epsilon);
  if (out.binding.epsilon < 0.0) {
    throw UsageError("--epsilon " + raw.epsilon + ": epsilon must be >= 0");
  }
  out.solver.threads = thread_count(raw.threads);
  out.threads_given = !raw.threads.empty();
  if (!raw.time_limit.empty()) {
    out.solver.time_limit = number_option("--time-limit", raw.time_limit);
    if (!(out.solver.time_limit > 0.0))
      throw UsageError("--time-limit " + raw.time_limit + ": the limit must be > 0 seconds");
  }
  if (!raw.max_boxes.empty()) {
    const double n = number_option("--max-boxes", raw.max_boxes);
    if (!(n >= 1.0 && n <= 1e15 && n == std::floor(n)))
      throw UsageError("--max-boxes " + raw.max_boxes + ": the limit must be a whole number >= 1");
    out.solver.max_boxes = static_cast<std::size_t>(n);
  }
  apply_params(model, raw.params, out);
  apply_fixes(model, raw.fixes, out);
  if (raw.set == cusp_set && !out.binding.fixes.empty())
    throw UsageError(
        "--fix does not apply to the set cusp: it holds its first joint at 0 itself (the other "
        "cusp configurations are those turned about its axis), and a slice of another joint is "
        "no cusp test");
  out.out = raw.out;
  out.checkpoint = raw.checkpoint;
  out.resume = raw.resume;
  if ((!raw.checkpoint.empty() || !raw.resume.empty()) && out.system == nullptr)
    throw UsageError("--checkpoint and --resume work for one set at a time, not for " + raw.set);
  if (!raw.aspects_of.empty()) choose_aspect_boundary(model, "--aspects-of", raw.aspects_of, out);
  if (!raw.of.empty()) choose_aspect_boundary(model, "--of", raw.of, out);
  apply_clearance(model, raw, out);
  apply_path(model, raw, out);
  apply_cuspidal(raw, out);
  out.solver.checkpoint_interval =
      interval_option("--checkpoint-interval", raw.checkpoint_interval);
  out.format = choose_format(raw);
  out.progress = progress_mode(raw.progress, isatty(STDERR_FILENO) != 0);
  out.solver.progress_interval = out.progress == ProgressMode::bar ? 0.25 : 2.0;
  if (!raw.progress_interval.empty())
    out.solver.progress_interval = interval_option("--progress-interval", raw.progress_interval);
  out.generic = raw.generic;
  out.info.mechanism = model.name;
  out.info.set = raw.set;
  out.info.sigma = out.solver.sigma;
  out.info.all_variables = raw.all_variables;
  // The aspects are the components of their free boxes: numbered by the run itself.
  out.info.components = raw.components || out.aspects_cspace != nullptr;
  out.info.components_given = out.aspects_cspace != nullptr;
  if (raw.certify && out.system == nullptr)
    throw UsageError("--certify applies to the search of one set, not to " + raw.set);
  out.info.certify = raw.certify;
  if (!raw.certified_sigma.empty()) {
    if (out.system == nullptr)
      throw UsageError("--certified-sigma applies to the search of one set, not to " + raw.set);
    out.solver.certified_sigma = number_option("--certified-sigma", raw.certified_sigma);
    if (!(out.solver.certified_sigma >= out.solver.sigma))
      throw UsageError("--certified-sigma " + raw.certified_sigma +
                       ": it must be at least --sigma (" + raw.sigma + ")");
    out.info.certify = true;  // its boxes are there because they are certified: say which
  }
  out.solver.refine_certified = raw.refine;
  out.solver.propagation = raw.propagation;
  if (!raw.refine_from.empty()) {
    out.solver.refine_from = number_option("--refine-from", raw.refine_from);
    if (!(out.solver.refine_from >= 1.0))
      throw UsageError("--refine-from " + raw.refine_from + ": the factor must be >= 1");
  }
  return out;
}

}  // namespace

std::optional<CliOptions> parse_cli(int argc, char** argv, const Model& model,
                                    std::ostream& help_out) {
  CLI::App app{std::string("Box approximations of the sets of the mechanism '") + model.name +
                   "' by branch-and-prune",
               argc > 0 ? argv[0] : model.name};
  app.footer(help_footer(model));
  RawOptions raw;
  define_options(app, raw);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    help_out << app.help();
    return std::nullopt;
  } catch (const CLI::ParseError& e) {
    throw UsageError(one_line(e.what()));
  }
  return validate(model, raw);
}

}  // namespace singc::detail
