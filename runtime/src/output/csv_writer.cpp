// The CSV result writer: a header line, then one line per solution box as it arrives.
#include "output/writers.hpp"

#include <optional>
#include <ostream>

namespace singc::detail {
namespace {

/// A CSV field, quoted when it holds a separator or a quote.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) {
    if (c == '"') quoted += '"';
    quoted += c;
  }
  return quoted + '"';
}

class CsvWriter final : public ResultWriter {
 public:
  CsvWriter(const QuadraticSystem& system, const RunInfo& info, std::ostream& out)
      : columns_(system, info.all_variables), set_(csv_field(info.set)), out_(out) {
    out_ << "types";
    for (const std::string& name : columns_.names()) {
      out_ << ',' << csv_field(name + ".lo") << ',' << csv_field(name + ".hi");
    }
    if (info.components) out_ << ",component";
    out_ << '\n';
  }

  void write_box(const Box& box) override { write_row(set_, box, std::nullopt); }

  void write_box(const Box& box, const std::vector<std::string>& types) override {
    write_row(joined(types), box, std::nullopt);
  }

  void write_box(const Box& box, const std::vector<std::string>& types, int component) override {
    write_row(joined(types), box, component);
  }

  void write_components(const std::vector<ComponentSummary>&) override {}  // in each row
  void write_topology(const Topology&) override {}                         // JSON only

  void finish(const SolverStats&) override { out_.flush(); }

 private:
  static std::string joined(const std::vector<std::string>& types) {
    std::string text;
    for (const std::string& type : types) text += (text.empty() ? "" : ";") + type;
    return csv_field(text);
  }

  void write_row(const std::string& types, const Box& box, std::optional<int> component) {
    out_ << types;
    for (const Interval& v : columns_.intervals(box)) {
      out_ << ',' << format_number(v.lo) << ',' << format_number(v.hi);
    }
    if (component) out_ << ',' << *component;
    out_ << '\n';
  }

  ResultColumns columns_;
  std::string set_;
  std::ostream& out_;
};

}  // namespace

std::unique_ptr<ResultWriter> make_csv_writer(const QuadraticSystem& system, const RunInfo& info,
                                              std::ostream& out) {
  return std::make_unique<CsvWriter>(system, info, out);
}

}  // namespace singc::detail
