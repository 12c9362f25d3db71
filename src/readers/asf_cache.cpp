#include "keypose/readers/asf_cache.hpp"

namespace keypose {

Result<AsfSkeleton> AsfCache::read(const std::string& path, Warnings& warnings) {
  std::lock_guard lock(mutex_);
  auto it = entries_.find(path);
  if (it == entries_.end()) {
    Warnings found;
    Result<AsfSkeleton> skeleton = read_asf(path, found);
    it = entries_.emplace(path, Entry{std::move(skeleton), std::move(found)}).first;
  }
  warnings.insert(warnings.end(), it->second.warnings.begin(), it->second.warnings.end());
  return it->second.skeleton;
}

}  // namespace keypose
