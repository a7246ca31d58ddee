// libFuzzer target: singplot's reader of solver results (CSV or JSON) gives a Result or an
// InputError for any text, never a crash or another exception.
#include <cstddef>
#include <cstdint>
#include <string>

#include "result.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)singplot::parse_result(text, "fuzz.csv");
  } catch (const singplot::InputError&) {
  }
  return 0;
}
