// Outward enclosures of the trigonometric maps between angles and their (cos, sin) variables.
#pragma once

#include <singc/interval.hpp>

namespace singc {

/// Encloses cos t for all t in `angle` (radians); [-1, 1] for a range of 2 pi or more.
Interval cos_enclosure(Interval angle);

/// Encloses sin t for all t in `angle` (radians); [-1, 1] for a range of 2 pi or more.
Interval sin_enclosure(Interval angle);

/// Encloses atan2(s, c) over the box `cosine` x `sine`, in radians. The result has lo in
/// (-pi, pi] and lo <= hi: a box straddling the negative x axis gets hi > pi. A box that
/// contains the origin gives [-pi, pi].
Interval atan2_enclosure(Interval cosine, Interval sine);

}  // namespace singc
