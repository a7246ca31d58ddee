// The writer of --components: boxes are held until the run ends, since a box's component is
// known only once every box is; then each goes to the format's writer with its id.
#include <singc/components.hpp>
#include <singc/model_sets.hpp>

#include <algorithm>
#include <map>
#include <tuple>

#include "output/writers.hpp"

namespace singc {

void add_to_component(std::vector<ComponentSummary>& components, int id,
                      const std::vector<Interval>& sides, const std::vector<std::string>& types) {
  if (id == int(components.size())) components.push_back({id, 0, sides, {}});
  ComponentSummary& c = components.at(std::size_t(id));
  ++c.boxes;
  for (std::size_t k = 0; k < sides.size(); ++k) c.bounds[k] = hull(c.bounds[k], sides[k]);
  for (const std::string& type : types)
    if (std::find(c.types.begin(), c.types.end(), type) == c.types.end()) c.types.push_back(type);
}

}  // namespace singc

namespace singc::detail {
namespace {

class ComponentsWriter final : public ResultWriter {
 public:
  ComponentsWriter(std::unique_ptr<ResultWriter> inner, const QuadraticSystem& system,
                   const RunInfo& info)
      : inner_(std::move(inner)), columns_(system, false), set_(info.set), sigma_(info.sigma) {
    for (std::size_t k = 0; k < columns_.quantity_columns(); ++k)
      angle_.push_back(system.quantities[k].kind == QuantityKind::angle);
  }

  void write_box(const Box& box, const BoxRecord& record) override {
    BoxRecord kept = record;
    if (kept.types.empty()) kept.types = {set_};
    held_.push_back({box, std::move(kept)});
  }
  void write_components(const std::vector<ComponentSummary>&) override {}  // made here
  void write_topology(const Topology&) override {}                         // made here

  void finish(const SolverStats& stats) override {
    std::vector<std::vector<Interval>> sides;
    for (const Held& h : held_) {
      std::vector<Interval> all = columns_.intervals(h.box);
      all.resize(angle_.size());  // the quantities only
      sides.push_back(std::move(all));
    }
    const std::vector<int> id = connected_components(sides, angle_, component_tolerance(sigma_));
    std::vector<ComponentSummary> components;
    for (std::size_t b = 0; b < held_.size(); ++b) {
      BoxRecord record = held_[b].record;
      record.component = id[b];
      inner_->write_box(held_[b].box, record);
      add_to_component(components, id[b], sides[b], record.types);
    }
    inner_->write_components(components);
    if (set_ == all_set) inner_->write_topology(topology(sides));
    inner_->finish(stats);
  }

 private:
  struct Held {
    Box box;
    BoxRecord record;
  };

  /// Each type's pieces, in the order the types first appear, and every pair of pieces that
  /// share boxes.
  Topology topology(const std::vector<std::vector<Interval>>& sides) const {
    Topology out;
    for (const Held& h : held_)
      for (const std::string& type : h.record.types)
        if (std::none_of(out.types.begin(), out.types.end(),
                         [&](const TypePieces& t) { return t.type == type; }))
          out.types.push_back({type, {}, {}});
    for (TypePieces& t : out.types) {
      std::vector<std::vector<Interval>> own;
      std::vector<std::size_t> boxes;
      for (std::size_t b = 0; b < held_.size(); ++b)
        if (std::find(held_[b].record.types.begin(), held_[b].record.types.end(), t.type) !=
            held_[b].record.types.end()) {
          own.push_back(sides[b]);
          boxes.push_back(b);
        }
      const std::vector<int> id = connected_components(own, angle_, component_tolerance(sigma_));
      t.ids.assign(held_.size(), -1);
      for (std::size_t k = 0; k < boxes.size(); ++k) {
        t.ids[boxes[k]] = id[k];
        add_to_component(t.pieces, id[k], own[k], {t.type});
      }
    }
    const auto piece = [&](const std::string& type, std::size_t b) {
      for (const TypePieces& t : out.types)
        if (t.type == type) return t.ids[b];
      return -1;
    };
    // The junctions in the order of their first box, found by their two types and pieces.
    std::map<std::tuple<std::string, std::string, int, int>, std::size_t> index;
    for (std::size_t b = 0; b < held_.size(); ++b) {
      const std::vector<std::string>& types = held_[b].record.types;
      for (std::size_t i = 0; i < types.size(); ++i)
        for (std::size_t j = i + 1; j < types.size(); ++j) {
          const int first = piece(types[i], b), second = piece(types[j], b);
          const auto [it, added] =
              index.try_emplace({types[i], types[j], first, second}, out.junctions.size());
          if (added) out.junctions.push_back({{types[i], types[j]}, {first, second}, {}});
          out.junctions[it->second].boxes.push_back(b);
        }
    }
    return out;
  }

  std::unique_ptr<ResultWriter> inner_;
  ResultColumns columns_;
  std::string set_;
  double sigma_;
  std::vector<bool> angle_;
  std::vector<Held> held_;
};

}  // namespace

std::unique_ptr<ResultWriter> make_components_writer(std::unique_ptr<ResultWriter> inner,
                                                     const QuadraticSystem& system,
                                                     const RunInfo& info) {
  return std::make_unique<ComponentsWriter>(std::move(inner), system, info);
}

}  // namespace singc::detail
