// The sets a generated model offers, by the names its solver (and the Python module) takes: its
// systems, `workspace` where that is its IO set, and `all` where it has every singularity type.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <singc/model.hpp>
#include <singc/singular_set.hpp>

namespace singc {

/// The SET word of the singular configurations labelled with their types.
inline constexpr const char* all_set = "all";
/// The workspace boundary's set, built for every mechanism with outputs (see Model::absent_sets).
inline constexpr const char* workspace_set = "workspace";

/// The SET word of the singularity-free regions of the C-space (singc/aspects.hpp).
inline constexpr const char* aspects_set = "aspects";
/// The SET word of the distance from a configuration to a singularity set (clearance.hpp).
inline constexpr const char* clearance_set = "clearance";
/// The SET word of a singularity-free path between two configurations (path.hpp).
inline constexpr const char* path_set = "path";
/// The SET words of a pose's inverse-kinematic solutions with their aspects, and of the
/// search for a pose two of whose solutions share an aspect (cuspidal.hpp).
inline constexpr const char* ik_set = "ik";
inline constexpr const char* cuspidal_set = "cuspidal";
/// The set of a 3R positioning arm's cusp points (several inverse-kinematic solutions meet),
/// part of its inverse set; `cuspidal` searches it too.
inline constexpr const char* cusp_set = "cusp";

/// The model's system of that name, or nullptr.
const SystemModel* find_system(const Model& model, std::string_view name);

/// The system that `workspace` computes when the model has none of that name: without joint
/// limits the workspace boundary of a mechanism with the sets of method.md section 2 is its IO
/// set (the outputs cannot move in some direction), and the frontend builds it once. nullptr
/// when the model has a workspace system, or lacks those sets.
const SystemModel* workspace_alias(const Model& model);

/// The system whose singularities bound the aspects by default (Model::aspect_boundary), when
/// the model has it and a C-space; nullptr otherwise (then `aspects` is not among its sets).
const SystemModel* default_aspect_boundary(const Model& model);

/// The system `name` as the boundary of `aspects` (--aspects-of): any system of the model but
/// the C-space and `workspace`; nullptr for another name.
const SystemModel* aspect_boundary(const Model& model, std::string_view name);

/// The names aspect_boundary() takes, in the model's order, for messages.
std::vector<std::string> aspect_boundary_names(const Model& model);

/// The systems of the set `all`, in singularity_types order, when the model has every one.
std::optional<std::array<const SystemModel*, singularity_types.size()>> singularity_models(
    const Model& model);

/// Every set name the model takes: its systems in order, then `workspace` (an alias), `all` and
/// `aspects` where they apply.
std::vector<std::string> set_names(const Model& model);

/// Why the model takes no set `name`, as the solvers and the Python module say it: the reason
/// it lacks a built-in set (Model::absent_sets), or that the name is unknown, with the sets it
/// takes.
std::string missing_set_message(const Model& model, std::string_view name);

}  // namespace singc
