// libFuzzer target: the proof reader (json_readers.hpp) on any bytes, under ASan and UBSan.
#include "json_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shadebook::fuzz::proof_one(data, size);
  return 0;
}
