// The LP-free refinement of a certified box (refine.hpp).
#include "certify/refine.hpp"

#include <singc/certify.hpp>

#include <algorithm>

namespace singc::detail {
namespace {

/// Narrows the unknowns of `box` to their Krawczyk image, then prunes it; false when a side
/// becomes empty (no solution in the box). One pass: an image costs about m^2 interval
/// products, and up to three passes (while one narrowed an unknown by a tenth) were slower.
bool contract(const QuadraticSystem& s, const Linearisation& lin, Box& box) {
  const std::vector<Interval> K = krawczyk_image(lin, box);
  for (std::size_t i = 0; i < K.size(); ++i) {
    Interval& X = box[std::size_t(lin.unknowns[i])];
    X = intersect(X, K[i]);
    if (X.is_empty()) return false;
  }
  return interval_prune(s, box);
}

/// The widest of `sides` in `box`, or -1 when there are none.
int widest(const Box& box, const std::vector<int>& sides) {
  int best = -1;
  for (const int v : sides)
    if (best < 0 || box[std::size_t(v)].width() > box[std::size_t(best)].width()) best = v;
  return best;
}

}  // namespace

bool kept_whole(const QuadraticSystem& system, const Box& box, double width,
                double certified_sigma) {
  return width < certified_sigma && certify(system, box).certified;
}

Refinement refine_certified(const QuadraticSystem& system, const OpenBox& box,
                            const Linearisation& lin, double sigma, double certified_sigma,
                            const std::vector<int>& measured, const SolutionCallback& on_solution) {
  Refinement out;
  std::vector<OpenBox> stack{box};
  while (!stack.empty()) {
    OpenBox piece = std::move(stack.back());
    stack.pop_back();
    ++out.pieces;
    if (!contract(system, lin, piece.box)) {
      out.explored.close(piece.depth);
      continue;
    }
    const int side = widest(piece.box, measured);
    const double width = side < 0 ? 0.0 : piece.box[std::size_t(side)].width();
    const bool coarse = width >= sigma && kept_whole(system, piece.box, width, certified_sigma);
    if (width < sigma || coarse) {
      out.kept_coarse += coarse ? 1 : 0;
      ++out.solutions;
      on_solution(piece.box);
      out.explored.close(piece.depth);
      continue;
    }
    // A measured parameter is split; a measured unknown too wide (a steep graph) narrows with
    // its parameters' piece, so the widest parameter is split then.
    const bool parameter =
        std::find(lin.parameters.begin(), lin.parameters.end(), side) != lin.parameters.end();
    const int split = parameter ? side : widest(piece.box, lin.parameters);
    if (split < 0 || (!parameter && piece.box[std::size_t(split)].width() < 1e-3 * sigma)) {
      out.left.push_back(std::move(piece));
      continue;
    }
    OpenBox upper = piece;
    Interval& lower_side = piece.box[std::size_t(split)];
    const double mid = lower_side.mid();
    lower_side.hi = mid;
    upper.box[std::size_t(split)].lo = mid;
    ++piece.depth;
    ++upper.depth;
    stack.push_back(std::move(upper));
    stack.push_back(std::move(piece));  // the lower half first, as the search does
  }
  return out;
}

}  // namespace singc::detail
