// `singplot --mechanism FILE.sym` (or ROBOT.urdf --tip LINK): the linkage drawn at a
// configuration (--at), or through the boxes of a result (--animate), from the options as
// given on the command line.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <singc/pose.hpp>

#include "result.hpp"

namespace singplot {

struct MechanismOptions {
  std::string mechanism;             // the .sym file, or a URDF file
  std::string tip, root;             // a URDF file's chain, as singc --tip and --root
  std::vector<std::string> outputs;  // and --outputs
  std::vector<std::string> at;       // RESULT[:ROW] and NAME=V,... specs, later ones override
  std::vector<std::string> params;   // NAME=V
  std::string animate;               // RESULT[:COMPONENT]
  double frame_seconds = 0.5;
  std::string output;
  std::string title;
  double width = 800, height = 600;
  double azimuth = -60, elevation = 30;
};

/// The quantity values of `--at` specs: a result file's box (RESULT:ROW, rows counted from 1,
/// the first by default) gives the middle of each of the mechanism's quantities; NAME=V,NAME=V
/// give values (angles in radians, or with a deg suffix). Throws InputError for a malformed
/// spec, a missing row or a NAME that is no quantity of the mechanism.
std::map<std::string, double> configuration_of(const std::vector<std::string>& specs,
                                               const singc::ir::Mechanism& mechanism);

/// The poses of `--animate RESULT[:COMPONENT]`: one per box of that component (every box
/// without one), in an order that walks along the set (each next box the nearest of those
/// left), each placed like --at, with `fixed` values for quantities the result lacks.
std::vector<singc::Pose> animation_poses(const singc::ir::Mechanism& mechanism,
                                         const std::string& spec,
                                         const std::map<std::string, double>& fixed,
                                         const std::map<std::string, double>& parameters);

/// The linkage at each of `boxes` (of `results`), placed like --at RESULT:ROW, as standalone
/// SVG pictures of width x height on one scale, for the --html page; "" for a box near which
/// no assembly is found. Throws as draw_mechanism does for a bad mechanism or --param.
std::vector<std::string> box_pictures(const MechanismOptions& options,
                                      const std::vector<Result>& results,
                                      const std::vector<BoxRef>& boxes, double width,
                                      double height);

/// Runs the mechanism mode: 0 on success. Throws InputError (and singc::CompileError,
/// singc::PoseError) for bad input.
int draw_mechanism(const MechanismOptions& options);

}  // namespace singplot
