// The CSV result writer: a header line, then one line per solution box as it arrives.
#include "output/writers.hpp"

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
      : columns_(system, info.all_variables),
        set_(csv_field(info.set)),
        components_(info.components),
        certify_(info.certify),
        out_(out) {
    out_ << "types";
    if (certify_) out_ << ",certified";
    for (const std::string& name : columns_.names()) {
      out_ << ',' << csv_field(name + ".lo") << ',' << csv_field(name + ".hi");
    }
    if (components_) out_ << ",component";
    out_ << '\n';
  }

  void write_box(const Box& box, const BoxRecord& record) override {
    out_ << (record.types.empty() ? set_ : joined(record.types));
    if (certify_) out_ << ',' << (record.certified ? '1' : '0');
    for (const Interval& v : columns_.intervals(box)) {
      out_ << ',' << format_number(v.lo) << ',' << format_number(v.hi);
    }
    if (components_) out_ << ',' << record.component;
    out_ << '\n';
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

  ResultColumns columns_;
  std::string set_;
  bool components_, certify_;
  std::ostream& out_;
};

}  // namespace

std::unique_ptr<ResultWriter> make_csv_writer(const QuadraticSystem& system, const RunInfo& info,
                                              std::ostream& out) {
  return std::make_unique<CsvWriter>(system, info, out);
}

}  // namespace singc::detail
