// ASF skeletons read once per batch: the AMC files of one CMU subject share its ASF, and
// parsing it again for each would cost a batch of short motions about a tenth of its time.
#pragma once

#include <cstddef>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "keypose/readers/asf_amc_reader.hpp"

namespace keypose {

/// Thread-safe. Keyed by the path as given; a file that changes during the batch is not re-read.
/// Keeps the most recently read few: a batch meets a subject's motions together (folders are
/// read in sorted order), and memory must not grow with the size of the database.
class AsfCache {
 public:
  static constexpr std::size_t capacity = 16;

  /// read_asf(path, warnings) the first time; a copy of that result (and its warnings) after.
  [[nodiscard]] Result<AsfSkeleton> read(const std::string& path, Warnings& warnings);

 private:
  struct Entry {
    Result<AsfSkeleton> skeleton;
    Warnings warnings;
  };
  std::mutex mutex_;
  std::vector<std::pair<std::string, Entry>> entries_;  ///< Oldest first.
};

}  // namespace keypose
