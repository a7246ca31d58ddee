// The frontend's public API: a .sym file in, the intermediate representation out, and the
// readable rendering of that IR that `singc --emit-equations` prints.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <singc/ir.hpp>

namespace singc {

/// A quantity fixed at compile time (`singc --fix NAME=V`): a slice of every set. Angles in
/// radians.
struct Fix {
  std::string quantity;
  double value = 0.0;
  bool degrees = false;  // written with a deg suffix: only an angle may be
};

/// A --fix that cannot be applied (an unknown name, a value outside the range, ...).
class FixError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// How a spatial linkage's links are placed (docs/language.md, "Spatial links and joints"):
/// their poses composed from the joint variables along the spanning tree (the default), or
/// each moving link's rotation matrix and origin as coordinates of their own, tied to the
/// joints by equations (`singc --frames variables`; measured against the first in
/// docs/results.md).
enum class LinkFrames { composed, variables };

/// How a parallel linkage's legs enter its systems (docs/language.md, "Legs"): each leg whose
/// joints only fix the distance between its ends (S-S, S-P-S, U-P-S) as that distance, its
/// passive joints left out (the default), or every joint as written (`singc --legs full`).
enum class LegForm { reduced, full };

/// Runs every frontend pass on the text of a .sym file: parse, resolve names, derive the
/// velocity matrix, fix the quantities of `fixes`, build each set's system in quadratic form.
/// Throws CompileError for bad input, FixError for bad fixes.
ir::Mechanism compile_mechanism(std::string_view text, const std::string& file,
                                const std::vector<Fix>& fixes = {},
                                LinkFrames frames = LinkFrames::composed,
                                LegForm legs = LegForm::reduced);

/// Reads and compiles a file; an unreadable file is a CompileError at its line 0.
ir::Mechanism compile_file(const std::string& path, const std::vector<Fix>& fixes = {},
                           LinkFrames frames = LinkFrames::composed,
                           LegForm legs = LegForm::reduced);

/// Which chain of a URDF file is the mechanism: from `root` (empty: the tree's root) to `tip`,
/// its joints' rates the inputs, the `outputs` components of the tip's twist the outputs
/// ("wx", "wy", "wz", "vx", "vy", "vz"; empty: all six, for an arm of six joints).
struct UrdfChain {
  std::string tip, root;
  std::vector<std::string> outputs;
};

/// A URDF file's chain as a mechanism (docs/language.md, "Robots from URDF"). Throws
/// CompileError for a file singc cannot read or a chain it does not have, FixError for bad
/// fixes.
ir::Mechanism compile_urdf(const std::string& path, const UrdfChain& chain,
                           const std::vector<Fix>& fixes = {},
                           LinkFrames frames = LinkFrames::composed);
/// The same, of a URDF file's text in memory; errors name `file`.
ir::Mechanism compile_urdf_text(std::string_view text, const std::string& file,
                                const UrdfChain& chain, const std::vector<Fix>& fixes = {});

/// The IR as text: variables with bounds and roles, L with its column groups, each system's
/// rows with the line they came from. Stable for the same input.
std::string print_equations(const ir::Mechanism& mechanism);

}  // namespace singc
