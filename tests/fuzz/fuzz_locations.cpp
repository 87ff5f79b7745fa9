// libFuzzer target: the locations reader (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "tests/fuzz/fuzz_inputs.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  causact::fuzz::readLocationsInput(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
