// Reads solver results: the CSV header `types,NAME.lo,NAME.hi,...` and its rows, or the JSON
// document with "columns" and "boxes". Every failure names the file and where in it.
#include "result.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <fstream>
#include <set>
#include <sstream>

namespace singplot {
namespace {

[[noreturn]] void fail(const std::string& where, const std::string& message) {
  throw InputError(where + ": " + message);
}

/// Splits one CSV line into fields; a field may be quoted with "" for a literal quote.
std::vector<std::string> csv_fields(const std::string& line) {
  std::vector<std::string> fields(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        fields.back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        fields.back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      fields.emplace_back();
    } else if (c != '\r') {
      fields.back() += c;
    }
  }
  return fields;
}

std::vector<std::string> split_types(const std::string& text) {
  std::vector<std::string> types;
  std::stringstream in(text);
  std::string type;
  while (std::getline(in, type, ';'))
    if (!type.empty()) types.push_back(type);
  return types;
}

bool parse_number(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

/// `all` when some box has several types, else the one set all boxes share.
std::string infer_set(const std::vector<ResultBox>& boxes) {
  std::set<std::string> seen;
  for (const ResultBox& b : boxes) {
    if (b.types.size() > 1) return "all";
    if (!b.types.empty()) seen.insert(b.types.front());
  }
  if (seen.size() == 1) return *seen.begin();
  return seen.empty() ? "" : "all";
}

/// The column names of a CSV header; repeated names (--all-variables repeats a coordinate's
/// name for its variable) keep their first pair, which holds the quantity. `keep` marks the
/// pairs kept.
std::vector<std::string> csv_columns(const std::vector<std::string>& header,
                                     const std::string& where, std::vector<bool>& keep) {
  if (header.empty() || header[0] != "types")
    fail(where, "expected a header starting with 'types', found '" + header[0] + "'");
  if (header.size() % 2 != 1) fail(where, "expected NAME.lo,NAME.hi pairs after 'types'");
  std::vector<std::string> names;
  for (std::size_t c = 1; c < header.size(); c += 2) {
    const std::string& lo = header[c];
    const std::string& hi = header[c + 1];
    const bool pair = lo.size() > 3 && lo.ends_with(".lo") && hi.size() > 3 &&
                      hi.ends_with(".hi") &&
                      lo.substr(0, lo.size() - 3) == hi.substr(0, hi.size() - 3);
    if (!pair) fail(where, "expected a NAME.lo,NAME.hi pair, found '" + lo + "," + hi + "'");
    const std::string name = lo.substr(0, lo.size() - 3);
    const bool fresh = std::find(names.begin(), names.end(), name) == names.end();
    keep.push_back(fresh);
    if (fresh) names.push_back(name);
  }
  return names;
}

/// A component id: -1 (in none) or a count.
bool parse_component(const std::string& text, int& id) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, id);
  return error == std::errc() && ptr == end && id >= -1;
}

Result parse_csv(const std::string& text, const std::string& path) {
  Result result;
  result.file = path;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  std::vector<bool> keep;
  bool component_column = false, certified_column = false;
  while (std::getline(in, line)) {
    ++line_number;
    const std::string where = path + ":" + std::to_string(line_number);
    if (line.empty() || line == "\r") continue;
    std::vector<std::string> fields = csv_fields(line);
    if (result.columns.empty() && keep.empty()) {
      // A solver's --components adds a last column, `component`, which plots do not need.
      std::vector<std::string> header = fields;
      component_column = header.size() > 1 && header.back() == "component";
      if (component_column) header.pop_back();
      // --certify adds a column `certified` (1 or 0) after `types`.
      certified_column = header.size() > 1 && header[1] == "certified";
      if (certified_column) header.erase(header.begin() + 1);
      result.columns = csv_columns(header, where, keep);
      continue;
    }
    const std::size_t wanted =
        2 * keep.size() + 1 + (component_column ? 1 : 0) + (certified_column ? 1 : 0);
    if (fields.size() != wanted)
      fail(where, "expected " + std::to_string(wanted) + " fields, found " +
                      std::to_string(fields.size()));
    if (certified_column) {
      if (fields[1] != "1" && fields[1] != "0")
        fail(where, "'" + fields[1] + "' is not a certified flag (1 or 0)");
      fields.erase(fields.begin() + 1);
    }
    ResultBox box;
    box.types = split_types(fields[0]);
    for (std::size_t p = 0; p < keep.size(); ++p) {
      if (!keep[p]) continue;
      Interval side;
      if (!parse_number(fields[2 * p + 1], side.lo) || !parse_number(fields[2 * p + 2], side.hi))
        fail(where,
             "'" + fields[2 * p + 1] + "," + fields[2 * p + 2] + "' is not a pair of numbers");
      if (!(side.lo <= side.hi)) fail(where, "lo > hi in column " + std::to_string(2 * p + 2));
      box.sides.push_back(side);
    }
    if (component_column && !parse_component(fields.back(), box.component))
      fail(where, "'" + fields.back() + "' is not a component id");
    result.boxes.push_back(std::move(box));
  }
  if (keep.empty()) fail(path + ":1", "empty file, expected a header 'types,NAME.lo,NAME.hi,...'");
  result.set = infer_set(result.boxes);
  return result;
}

/// The 1-based line of a byte offset, for JSON parse errors.
int line_of(const std::string& text, std::size_t byte) {
  byte = std::min(byte, text.size());
  return 1 +
         static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(byte), '\n'));
}

ResultBox json_box(const nlohmann::json& entry, const std::vector<std::string>& columns,
                   const std::string& where) {
  if (!entry.is_object()) fail(where, "a box must be an object");
  ResultBox box;
  const auto types = entry.find("types");
  if (types == entry.end() || !types->is_array()) fail(where, "missing \"types\" array");
  for (const auto& t : *types) {
    if (!t.is_string()) fail(where, "\"types\" must hold strings");
    box.types.push_back(t.get<std::string>());
  }
  for (const std::string& name : columns) {
    const auto side = entry.find(name);
    if (side == entry.end() || !side->is_array() || side->size() != 2 || !(*side)[0].is_number() ||
        !(*side)[1].is_number())
      fail(where, "\"" + name + "\" must be [lo, hi]");
    const Interval v{(*side)[0].get<double>(), (*side)[1].get<double>()};
    if (!(v.lo <= v.hi)) fail(where, "lo > hi in \"" + name + "\"");
    box.sides.push_back(v);
  }
  if (const auto component = entry.find("component"); component != entry.end()) {
    if (!component->is_number_integer()) fail(where, "\"component\" must be an integer");
    const auto id = component->get<long long>();
    if (id < -1 || id > 1000000000) fail(where, "\"component\" is out of range");
    box.component = int(id);
  }
  return box;
}

Result parse_json(const std::string& text, const std::string& path) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    // what() reads "[json.exception.parse_error.101] parse error at line L, column C: ...".
    std::string message = e.what();
    const std::size_t colon = message.find(": ");
    if (colon != std::string::npos) message = message.substr(colon + 2);
    fail(path + ":" + std::to_string(line_of(text, e.byte)), "malformed JSON: " + message);
  } catch (const nlohmann::json::exception& e) {
    // Found by fuzzing: a number too large for a double is out_of_range, not a parse_error.
    std::string message = e.what();
    const std::size_t bracket = message.find("] ");
    if (bracket != std::string::npos) message = message.substr(bracket + 2);
    fail(path, "malformed JSON: " + message);
  }
  Result result;
  result.file = path;
  if (!doc.is_object()) fail(path, "expected a JSON object");
  if (doc.contains("mechanism") && doc["mechanism"].is_string())
    result.mechanism = doc["mechanism"].get<std::string>();
  if (doc.contains("set") && doc["set"].is_string()) result.set = doc["set"].get<std::string>();
  if (const auto fixed = doc.find("fixed"); fixed != doc.end() && fixed->is_object())
    for (const auto& [name, value] : fixed->items())
      if (value.is_number()) result.fixed.emplace_back(name, value.get<double>());
  const auto columns = doc.find("columns");
  if (columns == doc.end() || !columns->is_array()) fail(path, "missing \"columns\" array");
  for (const auto& c : *columns) {
    if (!c.is_string()) fail(path, "\"columns\" must hold strings");
    const std::string name = c.get<std::string>();
    if (name != "types" && name != "variables") result.columns.push_back(name);
  }
  const auto boxes = doc.find("boxes");
  if (boxes == doc.end() || !boxes->is_array()) fail(path, "missing \"boxes\" array");
  for (std::size_t i = 0; i < boxes->size(); ++i)
    result.boxes.push_back(
        json_box((*boxes)[i], result.columns, path + ": box " + std::to_string(i + 1)));
  if (result.set.empty()) result.set = infer_set(result.boxes);
  return result;
}

}  // namespace

int Result::column(const std::string& name) const {
  const auto it = std::find(columns.begin(), columns.end(), name);
  return it == columns.end() ? -1 : static_cast<int>(it - columns.begin());
}

Result parse_result(const std::string& text, const std::string& path) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') return parse_json(text, path);
  return parse_csv(text, path);
}

Result read_result(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the file");
  return parse_result(text.str(), path);
}

}  // namespace singplot
