// Reading test inputs both from memory and from a file in tiny chunks, so that every token
// also crosses a buffer boundary somewhere.
#pragma once

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "keypose/core/motion.hpp"
#include "keypose/readers/text_scanner.hpp"

namespace keypose::test {

/// A file that removes itself.
class TempFile {
 public:
  explicit TempFile(std::string_view content, const std::string& suffix = ".bvh") {
    static int counter = 0;
    path_ = (std::filesystem::temp_directory_path() /
             ("keypose_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + suffix))
                .string();
    std::ofstream out(path_, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
  }
  ~TempFile() { std::filesystem::remove(path_); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  [[nodiscard]] const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// How a test feeds the scanner.
enum class Feed { memory, tiny_chunks };

inline std::unique_ptr<TextScanner> scanner_for(std::string_view text, Feed feed, std::unique_ptr<TempFile>& keep) {
  if (feed == Feed::memory) return TextScanner::from_memory(text, "test.bvh");
  keep = std::make_unique<TempFile>(text);
  auto opened = TextScanner::open_file(keep->path(), 64);
  return std::move(opened).value();
}

}  // namespace keypose::test
