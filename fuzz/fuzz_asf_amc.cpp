// libFuzzer target: the asf/amc reader on arbitrary bytes (see fuzz_drivers.hpp).
#include <cstddef>
#include <cstdint>

#include "fuzz_drivers.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  keypose::fuzz::run_asf_amc(std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
