// libFuzzer target: any text given to the URDF reader, as the chain to the link "tip" (the
// seeds name their tip so) with all six outputs, with two and with three, and from the link
// "base" (below a seed's floating base), ends in an IR or a user's CompileError, never in a
// crash, a hang, another exception, undefined behaviour, or an internal error (the frontend
// reports those as "internal: ..." CompileErrors, so that a user sees the file: here they are
// the bugs they are).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <string_view>

#include <singc/frontend.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const singc::UrdfChain& chain :
       {singc::UrdfChain{"tip", "", {}}, singc::UrdfChain{"tip", "", {"vx", "vy"}},
        singc::UrdfChain{"tip", "", {"vx", "vy", "vz"}},
        singc::UrdfChain{"tip", "base", {"vx", "vy", "vz"}}}) {
    try {
      const singc::ir::Mechanism m = singc::compile_urdf_text(text, "fuzz.urdf", chain);
      (void)singc::print_equations(m);
    } catch (const singc::CompileError& e) {
      // A clear error is a correct answer to bad input; an internal one is a bug.
      if (e.message().rfind("internal:", 0) == 0) {
        std::cerr << e.what() << "\n";
        std::abort();
      }
    }
  }
  return 0;
}
