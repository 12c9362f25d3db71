#include "number_baseline.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace keypose::bench {

namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

NumberScan scan_numbers(const std::string& path, std::vector<char>& buffer) {
  constexpr std::size_t chunk = 1 << 18;  // TextScanner's default
  if (buffer.size() < 2 * chunk) buffer.resize(2 * chunk);
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error("cannot open " + path + ": " + std::strerror(errno));
  NumberScan out;
  std::size_t kept = 0;  // bytes of an unfinished token carried to the next chunk
  for (;;) {
    const ssize_t got = ::read(fd, buffer.data() + kept, chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got < 0) throw std::runtime_error("cannot read " + path);
    out.bytes += static_cast<std::uint64_t>(got);
    const char* p = buffer.data();
    const char* const end = p + kept + static_cast<std::size_t>(got);
    const bool last = got == 0;
    for (;;) {
      while (p < end && is_space(*p)) ++p;
      const char* token = p;
      while (p < end && !is_space(*p)) ++p;
      if (p == end && !last) {  // may continue in the next chunk
        p = token;
        break;
      }
      if (token == p) break;
      double v = 0;
      const auto [stop, ec] = std::from_chars(token, p, v);
      if (ec == std::errc() && stop == p) {
        out.sum += v;
        ++out.numbers;
      }
    }
    if (last) break;
    kept = static_cast<std::size_t>(end - p);
    if (kept > chunk) throw std::runtime_error(path + " has a token longer than " + std::to_string(chunk) + " bytes");
    std::memmove(buffer.data(), p, kept);
  }
  ::close(fd);
  return out;
}

}  // namespace keypose::bench
