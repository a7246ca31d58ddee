// The JSON result writer: the run's header fields, then boxes streamed one by one, then the
// summary. nlohmann_json formats each piece; the document is never held whole.
#include "output/writers.hpp"

#include <nlohmann/json.hpp>

#include <ostream>

namespace singc::detail {
namespace {

using Json = nlohmann::ordered_json;

Json pairs_object(const std::vector<std::pair<std::string, double>>& pairs) {
  Json object = Json::object();
  for (const auto& [name, value] : pairs) object[name] = value;
  return object;
}

class JsonWriter final : public ResultWriter {
 public:
  JsonWriter(const QuadraticSystem& system, const RunInfo& info, std::ostream& out)
      : columns_(system, info.all_variables),
        set_(info.set),
        with_components_(info.components),
        certify_(info.certify),
        out_(out) {
    Json head = {{"mechanism", info.mechanism},
                 {"set", info.set},
                 {"sigma", info.sigma},
                 {"parameters", pairs_object(info.parameters)},
                 {"fixed", pairs_object(info.fixed)}};
    Json keys = Json::array({"types"});
    const std::vector<std::string>& names = columns_.names();
    for (std::size_t i = 0; i < columns_.quantity_columns(); ++i) keys.push_back(names[i]);
    if (info.all_variables) keys.push_back("variables");
    head["columns"] = keys;
    if (info.all_variables) {
      head["variables"] = std::vector<std::string>(
          names.begin() + static_cast<std::ptrdiff_t>(columns_.quantity_columns()), names.end());
    }
    std::string text = head.dump();
    text.pop_back();  // reopen the object to stream the boxes into it
    out_ << text << ",\"boxes\":[";
  }

  void write_box(const Box& box, const BoxRecord& record) override {
    write_entry(record.types.empty() ? Json::array({set_}) : Json(record.types), box, record);
  }

  void write_components(const std::vector<ComponentSummary>& components) override {
    components_ = ",\"components\":" + summaries(components).dump();
  }

  void write_topology(const Topology& topology) override {
    Json pieces = Json::object();
    for (const TypePieces& t : topology.types)
      pieces[t.type] = {{"ids", t.ids}, {"pieces", summaries(t.pieces)}};
    Json junctions = Json::array();
    for (const Junction& j : topology.junctions)
      junctions.push_back({{"types", {j.types[0], j.types[1]}},
                           {"pieces", {j.pieces[0], j.pieces[1]}},
                           {"boxes", j.boxes}});
    components_ += ",\"pieces\":" + pieces.dump() + ",\"junctions\":" + junctions.dump();
  }

  void finish(const SolverStats& stats) override {
    Json summary = {{"solution_boxes", stats.solution_boxes},
                    {"boxes_processed", stats.boxes_processed},
                    {"empty_boxes", stats.empty_boxes},
                    {"splits", stats.splits},
                    {"lps_solved", stats.lps_solved},
                    {"seconds", stats.seconds},
                    {"cpu_seconds", stats.cpu_seconds},
                    {"peak_memory_mb", stats.peak_memory_mb},
                    {"threads", stats.threads},
                    {"ranks", stats.ranks},
                    {"messages", stats.messages},
                    {"boxes_per_rank", stats.boxes_per_rank}};
    if (stats.certified_boxes) summary["certified_boxes"] = *stats.certified_boxes;
    // The share of the search space explored: 1 exactly for a complete run.
    summary["explored"] = stats.explored.value();
    out_ << "\n]";
    out_ << components_;
    out_ << ",\"summary\":" << summary.dump()
         << ",\"complete\":" << (stats.complete ? "true" : "false") << "}\n";
    out_.flush();
  }

 private:
  /// Components as JSON: id, boxes, bounds per quantity column, types.
  Json summaries(const std::vector<ComponentSummary>& components) const {
    Json list = Json::array();
    const std::vector<std::string>& names = columns_.names();
    for (const ComponentSummary& c : components) {
      Json bounds = Json::object();
      for (std::size_t i = 0; i < c.bounds.size(); ++i)
        bounds[names[i]] = Json::array({c.bounds[i].lo, c.bounds[i].hi});
      list.push_back({{"id", c.id}, {"boxes", c.boxes}, {"bounds", bounds}, {"types", c.types}});
    }
    return list;
  }

  void write_entry(Json types, const Box& box, const BoxRecord& record) {
    const std::vector<Interval> values = columns_.intervals(box);
    const std::vector<std::string>& names = columns_.names();
    Json entry = {{"types", std::move(types)}};
    if (certify_) entry["certified"] = record.certified;
    Json variables = Json::object();
    for (std::size_t i = 0; i < values.size(); ++i) {
      Json& target = i < columns_.quantity_columns() ? entry : variables;
      target[names[i]] = Json::array({values[i].lo, values[i].hi});
    }
    // Variables get their own object: a coordinate's variable shares its quantity's name.
    if (names.size() > columns_.quantity_columns()) entry["variables"] = std::move(variables);
    if (with_components_) entry["component"] = record.component;
    out_ << (first_ ? "\n" : ",\n") << entry.dump();
    first_ = false;
  }

  ResultColumns columns_;
  std::string set_;
  bool with_components_, certify_;
  std::ostream& out_;
  bool first_ = true;
  std::string components_;  // the "components" (and "pieces", "junctions") members, once written
};

}  // namespace

std::unique_ptr<ResultWriter> make_json_writer(const QuadraticSystem& system, const RunInfo& info,
                                               std::ostream& out) {
  return std::make_unique<JsonWriter>(system, info, out);
}

}  // namespace singc::detail
