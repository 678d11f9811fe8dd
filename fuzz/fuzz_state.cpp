// libFuzzer target: pdamp::fuzz::stateFile (fuzz/Entries.h).
#include "fuzz/Entries.h"

#include <cstddef>
#include <cstdint>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pdamp::fuzz::stateFile(data, size);
  return 0;
}
