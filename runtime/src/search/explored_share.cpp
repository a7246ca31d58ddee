// The exact share of a search done (explored_share.hpp): a sum of counts times 2^-depth,
// normalised like binary addition with carries when it is read.
#include <singc/explored_share.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <string>

namespace singc {

ExploredShare ExploredShare::leaving(const std::vector<int>& open_depths) {
  ExploredShare share;
  share.count(0, 1);  // the whole space, less each open box
  for (const int depth : open_depths) share.count(depth, -1);
  return share;
}

ExploredShare ExploredShare::of_fraction(double fraction) {
  if (!(fraction >= 0.0 && fraction <= 1.0))
    throw std::invalid_argument("a share of " + std::to_string(fraction) + ", not in [0, 1]");
  ExploredShare share;
  // Peel off the leading power of two until nothing is left: at most 1075 steps.
  while (fraction > 0.0) {
    int exponent = 0;
    std::frexp(fraction, &exponent);  // fraction is in [2^(exponent-1), 2^exponent)
    const int depth = 1 - exponent;
    share.close(depth);
    fraction -= std::ldexp(1.0, -depth);  // exact: that bit is set in fraction
  }
  return share;
}

ExploredShare ExploredShare::of_partial(double fraction) {
  return of_fraction(std::min(fraction, std::nextafter(1.0, 0.0)));
}

ExploredShare ExploredShare::of_tasks(std::size_t done, std::size_t tasks) {
  if (done >= tasks) return leaving({});
  return of_partial(double(done) / double(tasks));
}

ExploredShare ExploredShare::mean_of(const std::vector<ExploredShare>& stages) {
  bool whole = true;
  double sum = 0.0;
  for (const ExploredShare& stage : stages) {
    whole = whole && stage.whole();
    sum += stage.value();
  }
  if (whole) return leaving({});
  return of_partial(sum / double(stages.size()));
}

void ExploredShare::close(int depth) {
  count(depth, 1);
}

void ExploredShare::count(int depth, std::int64_t boxes) {
  if (depth < 0) throw std::invalid_argument("a box of negative depth " + std::to_string(depth));
  const auto k = static_cast<std::size_t>(depth);
  if (counts_.size() <= k) counts_.resize(k + 1, 0);
  counts_[k] += boxes;
}

void ExploredShare::add(const ExploredShare& other) {
  if (counts_.size() < other.counts_.size()) counts_.resize(other.counts_.size(), 0);
  for (std::size_t k = 0; k < other.counts_.size(); ++k) counts_[k] += other.counts_[k];
}

std::vector<std::int64_t> ExploredShare::normalised() const {
  std::vector<std::int64_t> bits = counts_;
  for (std::size_t k = bits.size(); k-- > 1;) {
    // Floor division, so that a negative count borrows from the depth above.
    std::int64_t carry = bits[k] / 2;
    if (bits[k] % 2 < 0) --carry;
    bits[k] -= 2 * carry;
    bits[k - 1] += carry;
  }
  return bits;
}

double ExploredShare::value() const {
  const std::vector<std::int64_t> bits = normalised();
  if (bits.empty()) return 0.0;
  double sum = 0.0;
  for (std::size_t k = bits.size(); k-- > 1;)
    if (bits[k] != 0) sum += std::ldexp(1.0, -static_cast<int>(k));
  sum += static_cast<double>(bits[0]);
  if (sum >= 1.0 && !whole(bits)) return std::nextafter(1.0, 0.0);  // an open box too deep
  return sum;
}

bool ExploredShare::whole() const {
  return whole(normalised());
}

bool ExploredShare::whole(const std::vector<std::int64_t>& bits) {
  if (bits.empty() || bits[0] != 1) return false;
  for (std::size_t k = 1; k < bits.size(); ++k)
    if (bits[k] != 0) return false;
  return true;
}

ExploredShare ExploredShare::of_counts(std::vector<std::int64_t> counts) {
  ExploredShare share;
  share.counts_ = std::move(counts);
  return share;
}

}  // namespace singc
