// What a result reports for a box: each quantity's interval (angles via atan2 of their cosine
// and sine sides) and optionally every variable's; and how numbers are printed.
#include <singc/angle.hpp>
#include <singc/result_writer.hpp>

#include <charconv>
#include <limits>
#include <numbers>

namespace singc {

ResultColumns::ResultColumns(const QuadraticSystem& system, bool all_variables) {
  const std::size_t quantity_count = system.quantities.size();
  std::vector<Source> quantity_sources(quantity_count);
  for (std::size_t i = 0; i < system.variables.size(); ++i) {
    const SystemVariable& v = system.variables[i];
    if (v.quantity < 0 || static_cast<std::size_t>(v.quantity) >= quantity_count) continue;
    Source& source = quantity_sources[static_cast<std::size_t>(v.quantity)];
    if (v.kind == VariableKind::coordinate || v.kind == VariableKind::cosine) {
      source.variable = static_cast<int>(i);
    } else if (v.kind == VariableKind::sine) {
      source.sine = static_cast<int>(i);
    }
  }
  for (std::size_t q = 0; q < quantity_count; ++q) {
    quantity_sources[q].angle = system.quantities[q].kind == QuantityKind::angle;
    names_.push_back(system.quantities[q].name);
    sources_.push_back(quantity_sources[q]);
  }
  quantity_columns_ = names_.size();
  if (!all_variables) return;
  for (std::size_t i = 0; i < system.variables.size(); ++i) {
    names_.push_back(system.variables[i].name);
    sources_.push_back({static_cast<int>(i), -1, false});
  }
}

std::vector<Interval> ResultColumns::intervals(const Box& box) const {
  std::vector<Interval> out;
  out.reserve(sources_.size());
  for (const Source& s : sources_) {
    if (s.angle && s.variable >= 0 && s.sine >= 0) {
      out.push_back(atan2_enclosure(box[static_cast<std::size_t>(s.variable)],
                                    box[static_cast<std::size_t>(s.sine)]));
    } else if (!s.angle && s.variable >= 0) {
      out.push_back(box[static_cast<std::size_t>(s.variable)]);
    } else {
      // A quantity the system does not mention is unconstrained.
      out.push_back(s.angle ? Interval(-std::numbers::pi, std::numbers::pi) : Interval::entire());
    }
  }
  return out;
}

std::string format_number(double v) {
  char buffer[64];
  const std::to_chars_result r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

}  // namespace singc
