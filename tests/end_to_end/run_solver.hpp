// Test helpers: run a solver binary as a user would, read back the boxes it wrote (CSV), and
// tell whether a known configuration lies in one.
#pragma once

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace singc::testing {

/// One CSV row: its types column and the [lo, hi] of every NAME.lo/NAME.hi column pair.
struct ResultBox {
  std::string types;
  std::map<std::string, std::pair<double, double>> sides;
  int component = -1;      // the last column `component` of --components and of `aspects`
  bool certified = false;  // with --certify
};

/// Whether a coordinate value lies in a box side [lo, hi], up to `margin`.
inline bool value_in(double v, std::pair<double, double> side, double margin) {
  return side.first - margin <= v && v <= side.second + margin;
}

/// Whether an angle lies in a box side up to `margin`, on the circle: results give angle sides
/// with lo in (-pi, pi] and hi up to lo + 2 pi, so t is tried with its turns either way.
inline bool angle_in(double t, std::pair<double, double> side, double margin) {
  for (double shift : {-2 * M_PI, 0.0, 2 * M_PI})
    if (value_in(t + shift, side, margin)) return true;
  return false;
}

/// The middle of a box's side of NAME.
inline double middle(const ResultBox& box, const std::string& name) {
  const auto side = box.sides.at(name);
  return 0.5 * (side.first + side.second);
}

struct Run {
  int exit_code = -1;
  std::string stderr_text;
  std::vector<std::string> columns;
  std::vector<ResultBox> boxes;
};

inline std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> split(const std::string& line, char sep) {
  std::vector<std::string> out;
  std::stringstream s(line);
  std::string cell;
  while (std::getline(s, cell, sep)) out.push_back(cell);
  return out;
}

/// Runs `solver ARGS --out <tmp>.csv` (paths are build-tree paths without spaces or quotes).
inline Run run_solver(const std::string& solver, const std::string& args, const std::string& tag) {
  const std::string out = std::string(SINGC_TEST_OUTPUT_DIR) + "/" + tag + ".csv";
  const std::string err = std::string(SINGC_TEST_OUTPUT_DIR) + "/" + tag + ".stderr";
  std::remove(out.c_str());
  const std::string command = solver + " " + args + " --out " + out + " 2> " + err;
  const int status = std::system(command.c_str());
  Run run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.stderr_text = read_file(err);
  std::ifstream in(out);
  std::string line;
  if (!std::getline(in, line)) return run;
  run.columns = split(line, ',');
  while (std::getline(in, line)) {
    const auto cells = split(line, ',');
    ResultBox box;
    box.types = cells.at(0);
    // --certify puts `certified` after `types`.
    const std::size_t first = run.columns.size() > 1 && run.columns[1] == "certified" ? 2 : 1;
    if (first == 2) box.certified = cells.at(1) == "1";
    for (std::size_t c = first; c + 1 < cells.size(); c += 2) {
      const std::string name = run.columns[c].substr(0, run.columns[c].size() - 3);
      box.sides[name] = {std::stod(cells[c]), std::stod(cells[c + 1])};
    }
    if (run.columns.back() == "component") box.component = std::stoi(cells.back());
    run.boxes.push_back(std::move(box));
  }
  return run;
}

/// Where run_solver(..., tag) wrote its --out file.
inline std::string output_file(const std::string& tag) {
  return std::string(SINGC_TEST_OUTPUT_DIR) + "/" + tag + ".csv";
}

/// A CSV table of numbers under a header row (a path's waypoints): a map per row.
inline std::vector<std::map<std::string, double>> read_table(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::vector<std::map<std::string, double>> rows;
  if (!std::getline(in, line)) return rows;
  const std::vector<std::string> columns = split(line, ',');
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = split(line, ',');
    std::map<std::string, double> row;
    for (std::size_t c = 0; c < columns.size() && c < cells.size(); ++c)
      row[columns[c]] = std::stod(cells[c]);
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace singc::testing
