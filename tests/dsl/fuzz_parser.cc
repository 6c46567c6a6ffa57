// libFuzzer target for the scenario language (built with -DUKEMI_FUZZ=ON; scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/dsl/fuzz_harness.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  ukemi::dsl_test::RunParserOnce(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
