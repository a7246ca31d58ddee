// Test helper: a small well-formedness check for the SVG that cairo writes: every tag closes
// in order, one root element. Enough to catch truncated or broken files; not a full parser.
#pragma once

#include <string>
#include <vector>

namespace singplot::testing {

struct XmlCheck {
  bool well_formed = false;
  std::string root;   // the root element's name
  std::string error;  // why it is not well-formed
};

inline XmlCheck check_xml(const std::string& text) {
  XmlCheck check;
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  auto fail = [&](const std::string& why) {
    check.error = why + " at byte " + std::to_string(i);
    return check;
  };
  while ((i = text.find('<', i)) != std::string::npos) {
    // Declarations, comments and character data hold no elements.
    for (const auto& [start, end] : {std::pair<std::string, std::string>{"<?", "?>"},
                                     {"<!--", "-->"},
                                     {"<![CDATA[", "]]>"},
                                     {"<!", ">"}}) {
      if (text.compare(i, start.size(), start) == 0) {
        const std::size_t close = text.find(end, i);
        if (close == std::string::npos) return fail("unterminated " + start);
        i = close + end.size();
        goto next;
      }
    }
    {
      const std::size_t close = text.find('>', i);
      if (close == std::string::npos) return fail("unterminated tag");
      const std::string tag = text.substr(i + 1, close - i - 1);
      const bool closing = !tag.empty() && tag[0] == '/';
      const bool empty = !tag.empty() && tag.back() == '/';
      const std::size_t name_start = closing ? 1 : 0;
      const std::string name =
          tag.substr(name_start, tag.find_first_of(" \t\r\n/", name_start) - name_start);
      if (name.empty()) return fail("tag without a name");
      if (closing) {
        if (open.empty() || open.back() != name) return fail("unexpected </" + name + ">");
        open.pop_back();
      } else {
        if (open.empty()) {
          ++roots;
          check.root = name;
        }
        if (!empty) open.push_back(name);
      }
      i = close + 1;
    }
  next:;
  }
  if (!open.empty()) return fail("<" + open.back() + "> not closed");
  if (roots != 1) return fail(std::to_string(roots) + " root elements");
  check.well_formed = true;
  return check;
}

}  // namespace singplot::testing
