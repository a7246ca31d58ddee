// The interactive page (--html): the plotted boxes as one self-contained HTML file, three.js
// and the data inlined, drawn as lit boxes the reader turns, zooms and clicks for values.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "draw.hpp"
#include "result.hpp"

namespace singplot {

struct HtmlOptions {
  /// More boxes than this are thinned for display (every k-th box of each large type); the
  /// page says so. Instanced boxes stay interactive at this count in a software renderer.
  std::size_t max_shown = 250000;
  /// With a mechanism (--mechanism): the linkage at boxes as SVG pictures of
  /// mechanism_width x mechanism_height ("" where it cannot be placed), as box_pictures
  /// draws it. At most max_drawn boxes are drawn: every box of a group of at most 50 shown,
  /// one in k of the others; a click on another box shows the nearest drawn one of its
  /// file, and the page says which.
  std::function<std::vector<std::string>(const std::vector<BoxRef>&)> draw_boxes;
  std::size_t max_drawn = 1000;
  double mechanism_width = 380, mechanism_height = 320;
};

/// The page for `plot` (whose boxes came from `results`, in project()'s order). Throws
/// std::runtime_error when three.js (Debian's libjs-three) cannot be read.
std::string html_page(const Plot& plot, const std::vector<Result>& results,
                      const HtmlOptions& options = {});

/// Writes a page to `path`; throws std::runtime_error when it cannot.
void write_page(const std::string& path, const std::string& page);

/// The page template (html/viewer.html, embedded at build time).
const char* viewer_template();

}  // namespace singplot
