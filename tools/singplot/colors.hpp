// Which colour a box gets: the paper's palette per type, the rule for a box with several
// types (its most specific type decides), and `--color TYPE=#rrggbb` overrides.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace singplot {

struct Rgb {
  double r = 0, g = 0, b = 0;  // each in [0, 1]
  bool operator==(const Rgb&) const = default;
};

/// Parses `#rrggbb`; throws InputError otherwise.
Rgb parse_rgb(const std::string& text);

/// `#rrggbb` of a colour (each channel clamped to [0, 1]): parse_rgb's inverse, for SVG and HTML.
std::string hex_rgb(const Rgb& c);

/// Text for an SVG or HTML element's content: `<`, `>` and `&` escaped.
std::string escape_markup(const std::string& text);

/// The known types, least specific first: the drawing order, so specific types end on top,
/// and the legend order. `cspace`, `forward`, `inverse`, `IO`, `RI`, `II`, `RO`, `RPM`, `IIM`,
/// then `workspace` (a set of its own).
const std::vector<std::string>& known_types();

/// The type that decides a box's colour: the most specific of its types in the order IIM,
/// RPM, RO, II, RI, IO, inverse, forward, cspace (workspace is never beside another); a box with
/// only unknown types is decided by its first one (or "" for none).
std::string deciding_type(const std::vector<std::string>& types);

/// The rank used for drawing order: position in known_types(), unknown types below cspace.
int type_rank(const std::string& type);

class Palette {
 public:
  /// The paper's colours: cspace blue, RI and IO green, RO and II red, RPM orange, IIM black,
  /// forward and inverse grey; workspace purple; unknown types grey.
  Palette();
  /// Overrides one type; `spec` is `TYPE=#rrggbb`. Throws InputError when malformed.
  void override_with(const std::string& spec);
  /// A type's colour; "component N" and "aspect N" (--color-by component) cycle through ten
  /// distinct colours by N.
  Rgb color(const std::string& type) const;

 private:
  std::map<std::string, Rgb> colors_;
};

}  // namespace singplot
