// A linkage placed at one configuration, for drawing it (`singplot --mechanism`): the assembled
// configuration nearest to given quantity values (a result box's middle, say), and where the
// links' points are there.
#pragma once

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <singc/ir.hpp>

namespace singc {

struct PlacedPoint {
  std::string name;
  std::array<double, 3> at{};  // world coordinates; z = 0 for a planar linkage
};

struct PlacedLink {
  std::string name;
  bool ground = false;
  bool output = false;  // its angular velocity or twist is an output
  std::vector<PlacedPoint> points;
};

struct Pose {
  std::string mechanism;
  bool spatial = false;
  /// The configuration the links are drawn at, one value per quantity (angles in radians,
  /// in (-pi, pi]), in the mechanism's order.
  std::vector<std::pair<std::string, double>> quantities;
  std::vector<PlacedLink> links;
  std::vector<ir::DrawnJoint> joints;              // indices into links and their points
  std::vector<std::pair<int, int>> output_points;  // link, point: point velocity outputs
};

/// A request that cannot be met: an unknown quantity, a mechanism without links, a start
/// from which no assembly is found. what() is the message for the user.
class PoseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Places the linkage at `values` (quantities by name; unknown names are refused) by Newton's
/// method with minimum-norm steps onto the assembly equations (the loops closed, cos^2 + sin^2
/// = 1), then evaluates every drawn point. With every quantity given (a box's middle), all
/// move to the assembly nearby; with some (a platform's pose), those are held and the others
/// start from the middle of their ranges. `parameters` override the defaults.
Pose pose_at(ir::Mechanism mechanism, const std::map<std::string, double>& values,
             const std::map<std::string, double>& parameters = {});

}  // namespace singc
