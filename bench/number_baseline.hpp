// The baseline every benchmark figure is compared with: read the file in the chunks the
// readers use and parse every white-space separated token with std::from_chars. The least
// any reader of these text formats must do.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace keypose::bench {

struct NumberScan {
  std::uint64_t bytes = 0;
  std::uint64_t numbers = 0;
  double sum = 0;  ///< Of every number, so that the parse cannot be optimised away.
};

/// Scans one file; `buffer` is reused between calls (one per thread).
NumberScan scan_numbers(const std::string& path, std::vector<char>& buffer);

}  // namespace keypose::bench
