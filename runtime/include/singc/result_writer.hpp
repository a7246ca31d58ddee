// Streaming writers of solution boxes (CSV and JSON): each box is written as it is found, and a
// file is only replaced once the run is complete.
//
// CSV: a header `types,Q.lo,Q.hi,...` (with certify `types,certified,Q.lo,...`; quantities,
// then with all_variables every variable, then with components `component`), then one row per
// box; `types` is the run's set, or the
// box's types joined with ';'. JSON:
// {"mechanism", "set", "sigma", "parameters", "fixed", "columns" (the keys of each box),
// ["variables" (with all_variables)], "boxes": [{"types": [set] or [type, ...], "Q": [lo, hi],
// ..., ["variables": {"V": [lo, hi], ...}]}], "summary", "complete": true}.
#pragma once

#include <singc/box.hpp>
#include <singc/quadratic_system.hpp>
#include <singc/solver.hpp>

#include <iosfwd>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace singc {

enum class ResultFormat { csv, json };

/// What a result file records about its run besides the boxes.
struct RunInfo {
  std::string mechanism;
  std::string set;
  double sigma = 0.0;
  std::vector<std::pair<std::string, double>> parameters;  ///< name, value
  std::vector<std::pair<std::string, double>> fixed;       ///< quantity name, value
  bool all_variables = false;                              ///< also report every solver variable
  /// Each box's connected component (--components): a `component` column last in CSV, a
  /// "component" per box and a "components" list in JSON. The boxes are then held until
  /// finish(), which numbers the components (singc/components.hpp).
  bool components = false;
  /// The run numbers the components itself (the set `aspects`, whose components are its free
  /// boxes' regions): the writers take the ids given to write_box, -1 for a box in none.
  bool components_given = false;
  /// Each box's certificate (--certify, singc/certify.hpp): a `certified` column (1 or 0)
  /// after `types` in CSV, "certified" per box in JSON.
  bool certify = false;
};

/// One connected component of a run's boxes.
struct ComponentSummary {
  int id = 0;
  std::size_t boxes = 0;
  std::vector<Interval> bounds;    ///< the hull of its boxes, per quantity column
  std::vector<std::string> types;  ///< every type among its boxes, in order of appearance
};

/// The pieces of one type among the boxes of an `all` run (--components): the connected
/// components of the boxes that have the type.
struct TypePieces {
  std::string type;
  std::vector<int> ids;  ///< per box of the run, its piece of this type; -1 without the type
  std::vector<ComponentSummary> pieces;
};

/// Where a piece of one type meets a piece of another: the boxes labelled with both (an RPM
/// point on an RO curve, two curves crossing).
struct Junction {
  std::string types[2];  ///< in the order of the boxes' types
  int pieces[2] = {-1, -1};
  std::vector<std::size_t> boxes;  ///< indices among the run's boxes, in output order
};

/// The pieces of every type of an `all` run and their junctions.
struct Topology {
  std::vector<TypePieces> types;
  std::vector<Junction> junctions;
};

/// Counts a box of component `id` in `components` (whose ids are 0, 1, ...: a new id is the
/// next one), widening its bounds by the box's quantity sides and adding its new types.
void add_to_component(std::vector<ComponentSummary>& components, int id,
                      const std::vector<Interval>& sides, const std::vector<std::string>& types);

/// The reported column groups of a system (each becomes NAME.lo, NAME.hi): every quantity in
/// declaration order, then with all_variables every solver variable.
class ResultColumns {
 public:
  ResultColumns(const QuadraticSystem& system, bool all_variables);

  /// Column group names, without the .lo/.hi suffix.
  const std::vector<std::string>& names() const { return names_; }
  /// The first quantity_columns() names are quantities, the rest solver variables.
  std::size_t quantity_columns() const { return quantity_columns_; }
  /// The reported intervals of a box, one per name; angles are atan2 enclosures of their
  /// cosine and sine sides.
  std::vector<Interval> intervals(const Box& box) const;

 private:
  /// Where a column's interval comes from: one variable, or the (cos, sin) pair of an angle.
  struct Source {
    int variable = -1;  ///< the coordinate or solver variable; for an angle, its cosine
    int sine = -1;      ///< the angle's sine variable, -1 for non-angles
    bool angle = false;
  };
  std::vector<std::string> names_;
  std::vector<Source> sources_;
  std::size_t quantity_columns_ = 0;
};

/// What is written beside a box's sides.
struct BoxRecord {
  std::vector<std::string> types;  ///< empty: the run's set (RunInfo::set)
  int component = -1;              ///< its component (RunInfo::components), -1 for none
  bool certified = false;          ///< certified by certify() (RunInfo::certify)
};

/// Receives solution boxes one by one, then the final statistics.
class ResultWriter {
 public:
  virtual ~ResultWriter() = default;
  /// Writes one box with what is known of it.
  virtual void write_box(const Box& box, const BoxRecord& record) = 0;
  /// Writes one solution box of the run's set.
  void write_box(const Box& box) { write_box(box, BoxRecord{}); }
  /// Writes one box with the given types (a box of the `all` set and its labels).
  void write_box(const Box& box, const std::vector<std::string>& types) {
    write_box(box, BoxRecord{types});
  }
  /// Writes the components, after the last box and before finish() (RunInfo::components).
  virtual void write_components(const std::vector<ComponentSummary>& components) = 0;
  /// Writes the pieces per type and their junctions, after the components, for `all` with
  /// --components: JSON's "pieces" and "junctions" (CSV has no place for them).
  virtual void write_topology(const Topology& topology) = 0;
  /// Writes the trailer and, for a file, moves it into place. Call once, after the last box.
  virtual void finish(const SolverStats& stats) = 0;
};

/// A writer to a stream the caller keeps alive.
std::unique_ptr<ResultWriter> make_stream_writer(ResultFormat format, const QuadraticSystem& system,
                                                 const RunInfo& info, std::ostream& out);

/// A writer to PATH.tmp that renames it over PATH in finish(); a writer destroyed before
/// finish() removes the temporary. Throws std::runtime_error when the file cannot be opened.
std::unique_ptr<ResultWriter> make_file_writer(ResultFormat format, const QuadraticSystem& system,
                                               const RunInfo& info, const std::string& path);

/// The shortest text of v that reads back as v (up to 17 significant digits).
std::string format_number(double v);

}  // namespace singc
