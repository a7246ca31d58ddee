// libFuzzer target: any text given to the URDF reader, as the chain to the link "tip" (the
// seeds name their tip so) with all six outputs and with two, ends in an IR or a
// CompileError, never in a crash, a hang, another exception or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <singc/frontend.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  for (const singc::UrdfChain& chain :
       {singc::UrdfChain{"tip", "", {}}, singc::UrdfChain{"tip", "", {"vx", "vy"}}}) {
    try {
      const singc::ir::Mechanism m = singc::compile_urdf_text(text, "fuzz.urdf", chain);
      (void)singc::print_equations(m);
    } catch (const singc::CompileError&) {
      // A clear error is a correct answer to bad input.
    }
  }
  return 0;
}
