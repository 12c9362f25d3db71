#include "keypose/readers/asf_cache.hpp"

#include <algorithm>

namespace keypose {

Result<AsfSkeleton> AsfCache::read(const std::string& path, Warnings& warnings) {
  std::lock_guard lock(mutex_);
  auto it = std::find_if(entries_.begin(), entries_.end(), [&](const auto& e) { return e.first == path; });
  if (it == entries_.end()) {
    if (entries_.size() == capacity) entries_.erase(entries_.begin());
    Warnings found;
    Result<AsfSkeleton> skeleton = read_asf(path, found);
    entries_.emplace_back(path, Entry{std::move(skeleton), std::move(found)});
    it = entries_.end() - 1;
  }
  warnings.insert(warnings.end(), it->second.warnings.begin(), it->second.warnings.end());
  return it->second.skeleton;
}

}  // namespace keypose
