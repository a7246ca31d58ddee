// Checkpoints as JSON (nlohmann): numbers are written with enough digits to read back the
// same doubles, and the infinite sides of auxiliary variables as the strings "inf", "-inf".
// Version 2 added the open boxes' depths ("open_depths"), from which a resumed run knows the
// share already explored; version 3 moved the solution boxes to a log of raw doubles beside
// the checkpoint (a run's memory no longer grows with them, nor a checkpoint's write time).
#include "cli/checkpoint.hpp"

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace singc::detail {
namespace {

using nlohmann::json;

json bound(double v) {
  if (std::isfinite(v)) return v;
  return v > 0 ? "inf" : "-inf";
}

double bound_of(const json& j) {
  if (j.is_number()) return j.get<double>();
  const std::string s = j.get<std::string>();
  if (s == "inf") return std::numeric_limits<double>::infinity();
  if (s == "-inf") return -std::numeric_limits<double>::infinity();
  throw std::invalid_argument("a box side '" + s + "' that is not a number");
}

json boxes(const std::vector<Box>& list) {
  json out = json::array();
  for (const Box& box : list) {
    json sides = json::array();
    for (const Interval& side : box) sides.push_back(json::array({bound(side.lo), bound(side.hi)}));
    out.push_back(std::move(sides));
  }
  return out;
}

std::vector<Box> boxes_of(const json& j, std::size_t sides) {
  std::vector<Box> out;
  for (const json& j_sides : j) {
    Box box;
    for (const json& side : j_sides) box.push_back({bound_of(side.at(0)), bound_of(side.at(1))});
    if (box.size() != sides)
      throw std::invalid_argument("an open box of " + std::to_string(box.size()) + " sides, not " +
                                  std::to_string(sides));
    out.push_back(std::move(box));
  }
  return out;
}

/// The log's first bytes: a tag, then the sides per box as a 64-bit count.
constexpr std::array<char, 8> log_tag{'s', 'i', 'n', 'g', 'c', 'l', 'o', 'g'};
constexpr std::size_t log_header_bytes = log_tag.size() + sizeof(std::uint64_t);

std::size_t box_bytes(std::size_t sides) {
  return 2 * sides * sizeof(double);
}

std::string file_name(const std::string& path) {
  return std::filesystem::path(path).filename().string();
}

}  // namespace

std::string solution_log_path(const std::string& checkpoint_path) {
  return checkpoint_path + ".solutions";
}

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  json fixes = json::array();
  for (const auto& [quantity, value] : c.fixes) fixes.push_back(json::array({quantity, value}));
  std::vector<Box> open;
  std::vector<int> depths;
  for (const OpenBox& box : c.open) {
    open.push_back(box.box);
    depths.push_back(box.depth);
  }
  const json doc = {{"singc_checkpoint", 3},
                    {"mechanism", c.mechanism},
                    {"set", c.set},
                    {"sigma", c.sigma},
                    {"rho", c.rho},
                    {"epsilon", c.epsilon},
                    {"parameters", c.parameters},
                    {"fixes", fixes},
                    {"sides", c.sides},
                    {"solution_log", file_name(solution_log_path(path))},
                    {"solution_boxes", c.solutions},
                    {"open", boxes(open)},
                    {"open_depths", depths}};
  const std::string temporary = path + ".tmp";
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    out << doc.dump() << "\n";
    out.flush();
    if (!out) throw std::runtime_error("cannot write the checkpoint " + temporary);
  }
  if (std::rename(temporary.c_str(), path.c_str()) != 0)
    throw std::runtime_error("cannot rename " + temporary + " to " + path);
}

Checkpoint read_checkpoint(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read the checkpoint " + path);
  try {
    const json doc = json::parse(in);
    const int version = doc.value("singc_checkpoint", 0);
    if (version == 1 || version == 2)
      throw std::invalid_argument("it was written by an earlier singc (checkpoint format " +
                                  std::to_string(version) + "); rerun the set");
    if (version != 3) throw std::invalid_argument("not a singc checkpoint");
    Checkpoint c;
    c.mechanism = doc.at("mechanism").get<std::string>();
    c.set = doc.at("set").get<std::string>();
    c.sigma = doc.at("sigma").get<double>();
    c.rho = doc.at("rho").get<double>();
    c.epsilon = doc.at("epsilon").get<double>();
    c.parameters = doc.at("parameters").get<std::vector<double>>();
    for (const json& f : doc.at("fixes"))
      c.fixes.emplace_back(f.at(0).get<int>(), f.at(1).get<double>());
    c.sides = doc.at("sides").get<std::size_t>();
    c.solutions = doc.at("solution_boxes").get<std::size_t>();
    if (doc.at("solution_log").get<std::string>() != file_name(solution_log_path(path)))
      throw std::invalid_argument(
          "its solution log is " + doc.at("solution_log").dump() + ", not the file beside it (" +
          file_name(solution_log_path(path)) + "): rename both files together");
    const std::vector<Box> open = boxes_of(doc.at("open"), c.sides);
    const std::vector<int> depths = doc.at("open_depths").get<std::vector<int>>();
    if (depths.size() != open.size())
      throw std::invalid_argument("it has " + std::to_string(open.size()) + " open boxes and " +
                                  std::to_string(depths.size()) + " depths");
    for (std::size_t k = 0; k < open.size(); ++k) {
      if (depths[k] < 0) throw std::invalid_argument("a box of negative depth");
      c.open.push_back({open[k], depths[k]});
    }
    return c;
  } catch (const json::exception& e) {
    throw std::invalid_argument("the checkpoint " + path + " is damaged: " + e.what());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument("the checkpoint " + path + " is damaged: " + e.what());
  }
}

std::string checkpoint_mismatch(const Checkpoint& saved, const Checkpoint& now) {
  if (saved.mechanism != now.mechanism) return "it is of mechanism '" + saved.mechanism + "'";
  if (saved.set != now.set) return "it is of the set " + saved.set;
  if (saved.sigma != now.sigma) return "its sigma differs";
  if (saved.rho != now.rho) return "its rho differs";
  if (saved.epsilon != now.epsilon) return "its epsilon differs";
  if (saved.parameters != now.parameters) return "its parameter values differ";
  if (saved.fixes != now.fixes) return "its fixed quantities differ";
  if (saved.sides != now.sides) return "its boxes have other sides";
  return {};
}

namespace {

/// Reads the log's header and checks it is a log of boxes of `sides` sides.
void check_log_header(std::istream& in, const std::string& path, std::size_t sides) {
  std::array<char, log_tag.size()> tag{};
  std::uint64_t logged_sides = 0;
  in.read(tag.data(), tag.size());
  in.read(reinterpret_cast<char*>(&logged_sides), sizeof logged_sides);
  if (!in || tag != log_tag) throw std::invalid_argument(path + " is not a singc solution log");
  if (logged_sides != sides)
    throw std::invalid_argument(path + " holds boxes of " + std::to_string(logged_sides) +
                                " sides, its checkpoint boxes of " + std::to_string(sides));
}

}  // namespace

void replay_solutions(const std::string& checkpoint_path, const Checkpoint& c,
                      const SolutionCallback& on_box) {
  const std::string path = solution_log_path(checkpoint_path);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument("cannot read the solution log " + path);
  check_log_header(in, path, c.sides);
  std::vector<double> numbers(2 * c.sides);
  Box box(c.sides);
  for (std::size_t b = 0; b < c.solutions; ++b) {
    in.read(reinterpret_cast<char*>(numbers.data()),
            static_cast<std::streamsize>(box_bytes(c.sides)));
    if (!in)
      throw std::invalid_argument(path + " holds " + std::to_string(b) +
                                  " solution boxes, its checkpoint names " +
                                  std::to_string(c.solutions));
    for (std::size_t i = 0; i < c.sides; ++i) box[i] = Interval{numbers[2 * i], numbers[2 * i + 1]};
    on_box(box);
  }
}

SolutionLog::SolutionLog(const std::string& checkpoint_path, std::size_t sides, std::size_t kept)
    : path_(solution_log_path(checkpoint_path)), sides_(sides), count_(kept) {
  if (kept > 0) {
    // The boxes past the checkpoint's count were found after it: the resumed run finds them
    // again. A log too short to hold its checkpoint's boxes must not be padded into one.
    const std::uintmax_t bytes = log_header_bytes + kept * box_bytes(sides);
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path_, error);
    if (error || size < bytes)
      throw std::invalid_argument("the solution log " + path_ +
                                  " is shorter than its checkpoint says");
    std::filesystem::resize_file(path_, bytes);
    out_.open(path_, std::ios::binary | std::ios::app);
  } else {
    out_.open(path_, std::ios::binary | std::ios::trunc);
    const std::uint64_t header_sides = sides;
    out_.write(log_tag.data(), log_tag.size());
    out_.write(reinterpret_cast<const char*>(&header_sides), sizeof header_sides);
  }
  if (!out_) throw std::runtime_error("cannot write the solution log " + path_);
}

void SolutionLog::append(const Box& box) {
  if (box.size() != sides_)
    throw std::logic_error("a box of " + std::to_string(box.size()) + " sides for a log of " +
                           std::to_string(sides_));
  for (const Interval& side : box) {
    out_.write(reinterpret_cast<const char*>(&side.lo), sizeof side.lo);
    out_.write(reinterpret_cast<const char*>(&side.hi), sizeof side.hi);
  }
  ++count_;
}

void SolutionLog::flush() {
  out_.flush();
  if (!out_) throw std::runtime_error("cannot write the solution log " + path_);
}

void SolutionLog::remove() {
  out_.close();
  std::error_code ignored;
  std::filesystem::remove(path_, ignored);
}

}  // namespace singc::detail
