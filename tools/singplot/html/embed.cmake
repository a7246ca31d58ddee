# Writes the page template html/viewer.html into a C++ source as one string, so that singplot
# carries its page with it (run at build time: cmake -DINPUT=... -DOUTPUT=... -P embed.cmake).
file(READ "${INPUT}" content)
file(WRITE "${OUTPUT}" "// Generated from tools/singplot/html/viewer.html by html/embed.cmake: edit that file.
#include \"html_view.hpp\"

namespace singplot {

const char* viewer_template() {
  return R\"singplot_html(${content})singplot_html\";
}

}  // namespace singplot
")
