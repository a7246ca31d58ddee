// Checkpoints as JSON (nlohmann): numbers are written with enough digits to read back the
// same doubles, and the infinite sides of auxiliary variables as the strings "inf", "-inf".
// Version 2 added the open boxes' depths ("open_depths"), from which a resumed run knows the
// share already explored.
#include "cli/checkpoint.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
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

std::vector<Box> boxes_of(const json& j) {
  std::vector<Box> out;
  for (const json& sides : j) {
    Box box;
    for (const json& side : sides) box.push_back({bound_of(side.at(0)), bound_of(side.at(1))});
    out.push_back(std::move(box));
  }
  return out;
}

}  // namespace

void write_checkpoint(const std::string& path, const Checkpoint& c) {
  json fixes = json::array();
  for (const auto& [quantity, value] : c.fixes) fixes.push_back(json::array({quantity, value}));
  std::vector<Box> open;
  std::vector<int> depths;
  for (const OpenBox& box : c.open) {
    open.push_back(box.box);
    depths.push_back(box.depth);
  }
  const json doc = {{"singc_checkpoint", 2},
                    {"mechanism", c.mechanism},
                    {"set", c.set},
                    {"sigma", c.sigma},
                    {"rho", c.rho},
                    {"epsilon", c.epsilon},
                    {"parameters", c.parameters},
                    {"fixes", fixes},
                    {"solutions", boxes(c.solutions)},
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
    if (version == 1)
      throw std::invalid_argument(
          "it was written by an earlier singc, without the open boxes' depths; rerun the set");
    if (version != 2) throw std::invalid_argument("not a singc checkpoint");
    Checkpoint c;
    c.mechanism = doc.at("mechanism").get<std::string>();
    c.set = doc.at("set").get<std::string>();
    c.sigma = doc.at("sigma").get<double>();
    c.rho = doc.at("rho").get<double>();
    c.epsilon = doc.at("epsilon").get<double>();
    c.parameters = doc.at("parameters").get<std::vector<double>>();
    for (const json& f : doc.at("fixes"))
      c.fixes.emplace_back(f.at(0).get<int>(), f.at(1).get<double>());
    c.solutions = boxes_of(doc.at("solutions"));
    const std::vector<Box> open = boxes_of(doc.at("open"));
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
  return {};
}

}  // namespace singc::detail
