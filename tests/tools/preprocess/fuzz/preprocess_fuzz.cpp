// libFuzzer target: the preprocessor over an in-memory tree built from the input (ASan + UBSan).
#include "fuzz_one.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shadebook::fuzz::fuzz_one(data, size);
  return 0;
}
