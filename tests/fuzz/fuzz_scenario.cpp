// libFuzzer entry point for the scenario reader (see fuzz_checks.hpp for what is checked).
#include <cstdio>
#include <cstdlib>

#include "fuzz/fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    divesim::fuzz::check_scenario(divesim::fuzz::as_text(data, size));
  } catch (const divesim::fuzz::Finding& f) {
    std::fprintf(stderr, "divesim fuzz_scenario: %s\n", f.what.c_str());
    std::abort();  // libFuzzer saves the input as crash-*
  }
  return 0;
}
