// libFuzzer target: the costs reader (json_readers.hpp) on any bytes, under ASan and UBSan.
#include "json_readers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  shadebook::fuzz::costs_one(data, size);
  return 0;
}
