// libFuzzer target: any text given to the .sym frontend ends in an IR or a CompileError, never
// in a crash, a hang, another exception or undefined behaviour.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include <singc/frontend.hpp>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const singc::ir::Mechanism m = singc::compile_mechanism(text, "fuzz.sym");
    (void)singc::print_equations(m);
  } catch (const singc::CompileError&) {
    // A clear error is a correct answer to bad input.
  }
  return 0;
}
