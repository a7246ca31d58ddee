// The writer of --components: boxes are held until the run ends, since a box's component is
// known only once every box is; then each goes to the format's writer with its id.
#include <singc/components.hpp>

#include <algorithm>

#include "writers.hpp"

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

  void write_box(const Box& box) override { held_.push_back({box, {set_}}); }
  void write_box(const Box& box, const std::vector<std::string>& types) override {
    held_.push_back({box, types});
  }
  void write_box(const Box& box, const std::vector<std::string>& types, int) override {
    held_.push_back({box, types});
  }
  void write_components(const std::vector<ComponentSummary>&) override {}  // made here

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
      inner_->write_box(held_[b].box, held_[b].types, id[b]);
      add_to_component(components, id[b], sides[b], held_[b].types);
    }
    inner_->write_components(components);
    inner_->finish(stats);
  }

 private:
  struct Held {
    Box box;
    std::vector<std::string> types;
  };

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
