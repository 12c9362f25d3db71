// Measuring: wall time, medians of interleaved runs, the page cache, and peak memory.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace keypose::bench {

/// Seconds `work` takes.
double time_seconds(const std::function<void()>& work);

[[nodiscard]] double median(std::vector<double> values);

/// Drops the file's pages from the page cache (POSIX_FADV_DONTNEED), so that the next read
/// comes from the disk. Only clean pages can be dropped: flush new files first.
void evict_from_page_cache(const std::filesystem::path& path);
/// The same for every regular file below `folder`.
void evict_folder_from_page_cache(const std::filesystem::path& folder);

/// Runs this program again as a child with `arguments` and returns the child's peak resident
/// memory (KiB, from wait4's rusage), or -1 when the child failed.
long child_peak_rss_kib(const std::vector<std::string>& arguments);

}  // namespace keypose::bench
