// The frontend driver: the passes in order, each from one printable stage to the next.
#include <singc/frontend.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>

#include "language/parser.hpp"
#include "language/resolve.hpp"
#include "systems/slice.hpp"
#include "systems/systems.hpp"
#include "systems/velocity.hpp"
#include "urdf/urdf.hpp"

namespace singc {
namespace {

std::string column_list(const ir::Mechanism& m, const std::vector<int>& columns) {
  std::string names;
  for (const int c : columns) names += (names.empty() ? "" : ", ") + m.velocity.columns[c].name;
  return names;
}

/// The rule of both forms: the inputs, when named, are as many as the degrees of freedom
/// (`mobility`, the dimension of the kernel of L at an assembled configuration), and the
/// outputs at most as many, or they could not move in every direction anywhere and the
/// workspace boundary would be everything. Fewer outputs than freedoms is a redundant mechanism.
void check_role_counts(const ir::Mechanism& m, int mobility, const SourceLocation& first_input) {
  const int inputs = m.velocity.input_count, outputs = m.velocity.output_count;
  const std::string freedoms = std::to_string(mobility) + " degree" + (mobility == 1 ? "" : "s") +
                               " of freedom (the dimension of the kernel of L at an assembled "
                               "configuration)";
  if (inputs > 0 && inputs != mobility)
    throw CompileError(first_input, std::to_string(inputs) + (inputs == 1 ? " input" : " inputs") +
                                        " but the mechanism has " + freedoms +
                                        ": name one input per degree of freedom");
  if (outputs > mobility)
    throw CompileError(m.velocity.first_output,
                       std::to_string(outputs) + " outputs but the mechanism has " + freedoms +
                           ": the outputs cannot move in every direction anywhere; name at most " +
                           std::to_string(mobility));
}

/// The checks of a linkage's velocity equation at generic assembled configurations: loop rows
/// that depend on each other everywhere (an overconstrained linkage: IIM would be everywhere),
/// passive rates that move with the inputs and outputs locked everywhere (an idle freedom: RPM
/// everywhere), inputs or outputs that never determine the motion, and as many inputs as the
/// linkage has degrees of freedom.
void check_assembly(const ir::Mechanism& m, const linkage::Linkage& linkage,
                    const linkage::Derivation& derivation) {
  const linkage::Assembly a = linkage::assemble(m);
  if (a.first_dependent_loop > 0) {
    const linkage::Joint& chord =
        linkage.joints[derivation.loop_joints[a.first_dependent_loop - 1]];
    throw CompileError(
        chord.location,
        "the twist rows of loop " + std::to_string(a.first_dependent_loop) + " (closed by joint '" +
            chord.name + "') depend on the others at every assembled configuration tried (the " +
            std::to_string(a.loop_rows) + " loop rows have rank " + std::to_string(a.loop_rank) +
            "): the linkage is overconstrained, as Bennett's 4R or a planar or spherical loop "
            "written in space, and L would be rank deficient everywhere; singc needs "
            "independent loop equations (write a planar linkage with (x, y) points)");
  }
  // Without inputs, a redundant arm's passive rates move with its outputs locked.
  if (!linkage.inputs.empty() && !a.idle_columns.empty())
    throw CompileError(linkage.joints.front().location,
                       "the passive rates " + column_list(m, a.idle_columns) +
                           " move with the inputs and outputs locked at every assembled "
                           "configuration tried: an idle freedom (as a link spinning about its "
                           "own axis), which would make every configuration RPM; remove it");
  check_role_counts(m, a.mobility,
                    linkage.inputs.empty() ? SourceLocation{} : linkage.inputs.front().location);
  // A redundant mechanism moves with its outputs locked; its sets need neither block square.
  if (m.velocity.input_count != m.velocity.output_count) return;
  if (a.forward_everywhere)
    throw CompileError(linkage.inputs.front().location,
                       "with the inputs locked the linkage still moves at every assembled "
                       "configuration tried: the inputs do not determine its motion, and every "
                       "configuration would be a forward singularity; choose other inputs");
  if (a.inverse_everywhere)
    throw CompileError(linkage.outputs.front().location,
                       "with the outputs locked the linkage still moves at every assembled "
                       "configuration tried: the outputs do not determine its motion, and every "
                       "configuration would be an inverse singularity; choose other outputs");
}

/// The equations form's check of the links form's rule: as many inputs as the mechanism's
/// degrees of freedom (the kernel of L at solutions of the constraints), so that a redundant
/// arm written with a passive angle, or one input too few, is not analysed as if it were not.
/// Constraints that Newton's method cannot solve from random starts leave it unchecked: the
/// configuration space's search will say whether they have solutions. So does a mechanism of
/// more than 100 coordinates and angles, where the dense Newton steps would cost more than the
/// rest of the compilation (a generated file of 1000 coordinates took over 120 s).
void check_mobility(const ir::Mechanism& m) {
  if (m.quantities.size() > 100) return;
  linkage::Assembly a;
  try {
    a = linkage::assemble(m);
  } catch (const CompileError&) {
    return;
  }
  SourceLocation first_input = {m.file, 1, 1};
  for (auto q = m.quantities.rbegin(); q != m.quantities.rend(); ++q)
    if (q->role == Role::input) first_input = q->role_location;
  check_role_counts(m, a.mobility, first_input);
}

/// Whether the file names inputs and outputs; without them (a file of `singular` matrices)
/// there is no velocity equation.
bool has_roles(const ir::Mechanism& mechanism) {
  for (const auto& q : mechanism.quantities)
    if (q.role != Role::passive) return true;
  return false;
}

/// A linkage's passes: derived and checked whole, then derived again for the slice.
void derive_linkage(ir::Mechanism& mechanism, const linkage::Linkage& linkage,
                    const SliceSymbols& slice, LinkFrames frames, LegForm legs) {
  const ir::Mechanism resolved_only = mechanism;
  const bool frame_variables = frames == LinkFrames::variables;
  const bool full_legs = legs == LegForm::full;
  const linkage::Derivation derivation =
      linkage::derive(linkage, mechanism, {{}, frame_variables, full_legs});
  const bool roles = !linkage.outputs.empty();
  if (roles) check_assembly(mechanism, linkage, derivation);
  if (!slice.empty()) {
    mechanism = resolved_only;
    linkage::derive(linkage, mechanism, {slice, frame_variables, full_legs});
  }
  // Without outputs, only the configuration space: L is not needed.
  if (!roles) {
    mechanism.velocity = {};
    for (auto& limit : mechanism.limits) limit.column = -1;
  }
}

/// Runs a pass over a file with every error but the user's (CompileError, FixError) reported
/// as an internal one of that file: whatever GiNaC, tinyxml2 or the standard library throw, a
/// user sees a diagnostic with the file, never a bare message from deep inside.
template <class Pass>
ir::Mechanism at_the_edge(const std::string& file, Pass&& pass) {
  try {
    return pass();
  } catch (const CompileError&) {
    throw;
  } catch (const FixError&) {
    throw;
  } catch (const std::exception& e) {
    throw CompileError({file, 0, 0}, std::string("internal: ") + e.what() +
                                         " (a bug in singc: please report it with this file)");
  }
}

ir::Mechanism compile_text(std::string_view text, const std::string& file,
                           const std::vector<Fix>& fixes, LinkFrames frames, LegForm legs) {
  const ast::Mechanism syntax = parse(text, file);
  Resolved resolved = resolve(syntax);
  ir::Mechanism mechanism = std::move(resolved.mechanism);
  const SliceSymbols slice = slice_symbols(fixes);
  if (resolved.linkage) {
    mechanism.read_from = resolved.linkage->read_from;
    mechanism.reading = resolved.linkage->reading;
    derive_linkage(mechanism, *resolved.linkage, slice, frames, legs);
  } else if (has_roles(mechanism)) {
    mechanism.velocity = derive_velocity_matrix(mechanism);
    check_mobility(mechanism);
  }
  if (!fixes.empty()) fix_quantities(mechanism, fixes, slice);
  mechanism.absent_sets = absent_sets(mechanism);
  mechanism.aspect_boundary = aspect_boundary(mechanism);
  mechanism.absent_workspace = absent_workspace(mechanism);
  mechanism.systems = build_systems(mechanism);
  return mechanism;
}

/// --outputs as twist components, 0 to 5 for wx ... vz, in that order.
std::vector<int> twist_parts(const std::vector<std::string>& outputs) {
  static const char* const parts[] = {"wx", "wy", "wz", "vx", "vy", "vz"};
  std::vector<int> chosen;
  for (const std::string& output : outputs) {
    const auto it = std::find(std::begin(parts), std::end(parts), output);
    if (it == std::end(parts))
      throw FixError("--outputs: '" + output +
                     "' is no component of a twist (wx, wy, wz, vx, vy or vz)");
    const int part = int(it - std::begin(parts));
    if (std::find(chosen.begin(), chosen.end(), part) != chosen.end())
      throw FixError("--outputs: '" + output + "' is named twice");
    chosen.push_back(part);
  }
  std::sort(chosen.begin(), chosen.end());
  return chosen;
}

/// The fixes with each joint named as the URDF file writes it renamed as singc names it; a
/// follower (<mimic>) has no quantity to fix.
std::vector<Fix> robot_fixes(const urdf::Robot& robot, std::vector<Fix> fixes) {
  for (Fix& fix : fixes) {
    if (const auto it = robot.joint_names.find(fix.quantity); it != robot.joint_names.end())
      fix.quantity = it->second;
    if (const auto it = robot.followers.find(fix.quantity); it != robot.followers.end())
      throw FixError("--fix " + fix.quantity + ": joint " + fix.quantity + " follows " +
                     it->second + " (<mimic>) and has no value of its own; fix " + it->second);
  }
  return fixes;
}

ir::Mechanism robot_mechanism(const urdf::Robot& robot, const std::string& path,
                              const std::vector<Fix>& written_fixes, LinkFrames frames) {
  const std::vector<Fix> fixes = robot_fixes(robot, written_fixes);
  ir::Mechanism mechanism;
  mechanism.name = robot.name;
  mechanism.file = path;
  mechanism.read_from = path;
  mechanism.reading = robot.description;
  const SliceSymbols slice = slice_symbols(fixes);
  derive_linkage(mechanism, robot.linkage, slice, frames, LegForm::reduced);
  if (!fixes.empty()) fix_quantities(mechanism, fixes, slice);
  mechanism.absent_sets = absent_sets(mechanism);
  mechanism.aspect_boundary = aspect_boundary(mechanism);
  mechanism.absent_workspace = absent_workspace(mechanism);
  mechanism.systems = build_systems(mechanism);
  return mechanism;
}

}  // namespace

ir::Mechanism compile_mechanism(std::string_view text, const std::string& file,
                                const std::vector<Fix>& fixes, LinkFrames frames, LegForm legs) {
  return at_the_edge(file, [&] { return compile_text(text, file, fixes, frames, legs); });
}

ir::Mechanism compile_urdf(const std::string& path, const UrdfChain& chain,
                           const std::vector<Fix>& fixes, LinkFrames frames) {
  return at_the_edge(path, [&] {
    const urdf::Selection selection{chain.root, chain.tip, twist_parts(chain.outputs)};
    return robot_mechanism(urdf::read_robot(path, selection), path, fixes, frames);
  });
}

ir::Mechanism compile_urdf_text(std::string_view text, const std::string& file,
                                const UrdfChain& chain, const std::vector<Fix>& fixes) {
  return at_the_edge(file, [&] {
    const urdf::Selection selection{chain.root, chain.tip, twist_parts(chain.outputs)};
    return robot_mechanism(urdf::read_robot_text(text, file, selection), file, fixes,
                           LinkFrames::composed);
  });
}

ir::Mechanism compile_file(const std::string& path, const std::vector<Fix>& fixes,
                           LinkFrames frames, LegForm legs) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CompileError({path, 0, 0}, "cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return compile_mechanism(text.str(), path, fixes, frames, legs);
}

}  // namespace singc
