#include "keypose/readers/text_scanner.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <system_error>

#if defined(__SSE2__) && !defined(KEYPOSE_SIMD_REFERENCE)
#include <emmintrin.h>
#define KEYPOSE_WHITE_SPACE_SSE2 1
#endif

#include "../core/vector_kernels.hpp"
#include "keypose/core/limits.hpp"
#include "keypose/io/input_file.hpp"
#include "short_decimal.hpp"

namespace keypose {

namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const char x = (a[i] >= 'A' && a[i] <= 'Z') ? static_cast<char>(a[i] - 'A' + 'a') : a[i];
    if (x != b[i]) return false;
  }
  return true;
}

std::string shorten(std::string_view token) {
  constexpr std::size_t limit = 40;
  std::string out;
  for (char c : token.substr(0, limit)) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      static const char hex[] = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  if (token.size() > limit) out += "...";
  return out;
}

/// The power of ten of a decimal number's leading digit ("123" 2, "0.05" -2, "1e-400" -400),
/// saturated; for a number from_chars called out of range, negative means underflow.
long long decimal_magnitude(std::string_view text) {
  if (!text.empty() && text.front() == '-') text.remove_prefix(1);
  const std::size_t e = text.find_first_of("eE");
  long long exponent = 0;
  if (e != std::string_view::npos) {
    std::string_view digits = text.substr(e + 1);
    const bool negative = !digits.empty() && digits.front() == '-';
    if (!digits.empty() && (digits.front() == '-' || digits.front() == '+')) digits.remove_prefix(1);
    for (char c : digits) exponent = std::min<long long>(exponent * 10 + (c - '0'), 1'000'000'000);
    if (negative) exponent = -exponent;
    text = text.substr(0, e);
  }
  const std::size_t point = std::min(text.find('.'), text.size());
  const std::size_t first = text.find_first_not_of("0.");
  if (first == std::string_view::npos) return -1;  // all zeros: no magnitude at all
  const long long lead =
      first < point ? static_cast<long long>(point - first) - 1 : -static_cast<long long>(first - point);
  return lead + exponent;
}

}  // namespace

NumberProblem parse_number(std::string_view token, double& value) {
  const char* p = token.data();
  if (detail::parse_plain_decimal(p, p + token.size(), value) == p + token.size()) return NumberProblem::none;
  const char* const end = p + token.size();
  if (p != end && *p == '+') {
    ++p;
    if (p != end && (*p == '+' || *p == '-')) return NumberProblem::not_a_number;
  }
  const char* body = (p != end && *p == '-') ? p + 1 : p;
  if (body == end || !(is_digit(*body) || *body == '.')) {
    const std::string_view word(body, static_cast<std::size_t>(end - body));
    if (equals_ignoring_case(word, "nan") || equals_ignoring_case(word, "inf") ||
        equals_ignoring_case(word, "infinity")) {
      return NumberProblem::not_finite;
    }
    return NumberProblem::not_a_number;
  }
  const auto [stop, ec] = std::from_chars(p, end, value);
  if (ec == std::errc::result_out_of_range) {
    // Underflow is a zero, overflow an error: tell them apart by the decimal magnitude.
    if (decimal_magnitude(std::string_view(p, static_cast<std::size_t>(stop - p))) < 0) {
      value = (*p == '-') ? -0.0 : 0.0;
    } else {
      return NumberProblem::too_large;
    }
  } else if (ec != std::errc()) {
    return NumberProblem::not_a_number;
  }
  if (stop != end) {
    const char c = *stop;
    if (c == ',') return NumberProblem::decimal_comma;
    if (c == '#') return NumberProblem::not_finite;  // 1.#QNAN, 1.#INF, -1.#IND
    if (c == '-' || c == '+' || c == '.' || is_digit(c)) return NumberProblem::glued;
    return NumberProblem::not_a_number;
  }
  return NumberProblem::none;
}

std::string describe(NumberProblem problem, std::string_view token) {
  const std::string t = "'" + shorten(token) + "'";
  switch (problem) {
    case NumberProblem::none: return "no problem";
    case NumberProblem::not_a_number: return "expected a number, found " + t;
    case NumberProblem::glued: return t + " holds two numbers with no space between them";
    case NumberProblem::decimal_comma: return t + " uses a decimal comma; numbers need a decimal point";
    case NumberProblem::not_finite: return t + " is not a finite number";
    case NumberProblem::too_large: return t + " is too large for a double";
    case NumberProblem::end_of_input: break;
  }
  return "expected a number, found the end of the file";
}

TextScanner::TextScanner(std::string name, int fd, std::size_t chunk_bytes)
    : name_(std::move(name)), fd_(fd), buffer_(chunk_bytes + 1 + padding, '\0') {}

TextScanner::~TextScanner() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::unique_ptr<TextScanner>> TextScanner::open_file(const std::string& path, std::size_t chunk_bytes) {
  Result<int> fd = open_input_file(path, "the file");
  if (!fd) return std::move(fd).error();
  std::unique_ptr<TextScanner> scanner(new TextScanner(path, *fd, chunk_bytes < 64 ? 64 : chunk_bytes));
  struct stat st {};
  if (::fstat(*fd, &st) == 0 && S_ISREG(st.st_mode)) scanner->size_ = static_cast<std::uint64_t>(st.st_size);
  return scanner;
}

std::unique_ptr<TextScanner> TextScanner::from_memory(std::string_view text, std::string name) {
  std::unique_ptr<TextScanner> scanner(new TextScanner(std::move(name), -1, text.size()));
  std::memcpy(scanner->buffer_.data(), text.data(), text.size());
  scanner->end_ = text.size();
  scanner->buffer_[scanner->end_] = '\0';
  scanner->eof_ = true;
  scanner->size_ = text.size();
  return scanner;
}

std::optional<std::size_t> TextScanner::records_left(std::uint64_t since, std::size_t records) const {
  const std::uint64_t at = offset();
  if (!size_ || records == 0 || at <= since || *size_ < at) return std::nullopt;
  const double per_record = static_cast<double>(at - since) / static_cast<double>(records);
  return static_cast<std::size_t>(static_cast<double>(*size_ - at) / per_record);
}

bool TextScanner::refill(std::size_t& keep_from) {
  if (eof_) return false;
  const std::size_t keep = end_ - keep_from;
  if (keep > max_token_bytes) {
    // A word or line this long is no name, keyword or number: stop holding it, and end the
    // input here with the reason.
    stop_overlong(keep);
    return false;
  }
  if (keep_from > 0) {
    std::memmove(buffer_.data(), buffer_.data() + keep_from, keep);
    buffer_offset_ += keep_from;
    pos_ -= keep_from;
    end_ = keep;
    keep_from = 0;
  }
  if (end_ + 1 + padding >= buffer_.size()) buffer_.resize(buffer_.size() * 2);  // one token longer than a chunk
  ssize_t got;
  do {
    got = ::read(fd_, buffer_.data() + end_, buffer_.size() - 1 - padding - end_);
  } while (got < 0 && errno == EINTR);
  if (got <= 0) {
    // A read error ends the input like EOF; the reader then reports what is missing.
    eof_ = true;
    buffer_[end_] = '\0';
    return false;
  }
  end_ += static_cast<std::size_t>(got);
  buffer_[end_] = '\0';
  return true;
}

int TextScanner::peek() {
  if (pos_ == end_) {
    std::size_t keep = pos_;
    if (!refill(keep)) return -1;
  }
  return static_cast<unsigned char>(buffer_[pos_]);
}

bool TextScanner::at_end() { return peek() < 0; }

bool TextScanner::at_line_end() {
  const int c = peek();
  return c < 0 || c == '\n' || c == '\r';
}

Status TextScanner::check_text_start() {
  if (at_end()) {
    return make_error(ErrorKind::bad_input, SourceLocation{name_, 0, 0}, "the file is empty",
                      "is this the right file? It holds no byte");
  }
  // The first chunk is in the buffer now; look at up to 4 KiB of it.
  const std::string_view head(buffer_.data() + pos_, std::min<std::size_t>(end_ - pos_, 4096));
  if (head.starts_with("\xFF\xFE") || head.starts_with("\xFE\xFF") ||
      head.starts_with(std::string_view("\x00\x00\xFE\xFF", 4))) {
    return make_error(ErrorKind::bad_input, SourceLocation{name_, 1, 1}, "the file is UTF-16 or UTF-32 text",
                      "convert it to UTF-8 (for example: iconv -f UTF-16 -t UTF-8)");
  }
  if (head.find('\0') != std::string_view::npos) {
    return make_error(ErrorKind::bad_input, SourceLocation{name_, 1, 1},
                      "the file holds binary data (NUL bytes), not text",
                      "is this the right file? UTF-16 text without a byte order mark also looks like this");
  }
  if (head.starts_with("\xEF\xBB\xBF")) {
    pos_ += 3;
    line_start_ = buffer_offset_ + pos_;
  }
  return {};
}

int TextScanner::skip_space() {
  int breaks = 0;
  for (;;) {
    const char c = buffer_[pos_];
    if (c == ' ' || c == '\t' || c == '\v' || c == '\f') {
      ++pos_;
    } else if (c == '\n') {
      ++pos_;
      new_line();
      ++breaks;
    } else if (c == '\r') {
      ++pos_;
      if (peek() == '\n') ++pos_;
      new_line();
      ++breaks;
    } else if (c == '\0' && pos_ == end_) {
      std::size_t keep = pos_;
      if (!refill(keep)) return breaks;
    } else {
      return breaks;
    }
  }
}

void TextScanner::skip_blanks() {
  for (;;) {
    const char c = buffer_[pos_];
    if (c == ' ' || c == '\t' || c == '\v' || c == '\f') {
      ++pos_;
    } else if (c == '\0' && pos_ == end_) {
      std::size_t keep = pos_;
      if (!refill(keep)) return;
    } else {
      return;
    }
  }
}

void TextScanner::skip_line() {
  for (;;) {
    const int c = peek();
    if (c < 0) return;
    ++pos_;
    if (c == '\n') {
      new_line();
      return;
    }
    if (c == '\r') {
      if (peek() == '\n') ++pos_;
      new_line();
      return;
    }
  }
}

std::string_view TextScanner::token(bool braces) {
  mark_token();
  std::size_t start = pos_;
  for (;;) {
    const char c = buffer_[pos_];
    if (c == '\0') {
      if (pos_ == end_ && refill(start)) continue;
      break;  // end of input, or a NUL byte: the caller sees a token it cannot use
    }
    if (is_space(c)) break;
    if (braces && (c == '{' || c == '}')) {
      if (pos_ == start) ++pos_;
      break;
    }
    ++pos_;
  }
  if (pos_ - start > max_token_bytes) stop_overlong(pos_ - start);
  return {buffer_.data() + start, pos_ - start};
}

const char* TextScanner::past_line_breaks(const char*& line_begin, int& breaks) const {
  const char* p = buffer_.data() + pos_;
  breaks = 0;
  line_begin = nullptr;
  for (;;) {
    const char c = *p;
    if (c == ' ' || c == '\t') {
      ++p;
    } else if (c == '\n' || (c == '\r' && p[1] == '\n')) {
      p += c == '\n' ? 1 : 2;
      ++breaks;
      line_begin = p;
    } else {
      break;
    }
  }
  return breaks > 0 ? p : nullptr;
}

namespace {

/// A number short_decimal does not take, as next_number would take it: the end, or nullptr
/// when it is not a number or not followed by white space inside the buffer.
[[gnu::noinline]] const char* other_number(const char* start, double& value) {
  double v = 0;
  const char* p = detail::parse_plain_decimal_padded(start, v);
  if (p == nullptr) {
    // Another form of number ("1e-30", 20 digits): parse_number, as the reader would.
    p = start;
    while (*p != ' ' && *p != '\t' && *p != '\n' && *p != '\r' && *p != '\0' && *p != '\v' && *p != '\f') ++p;
    if (parse_number(std::string_view(start, static_cast<std::size_t>(p - start)), v) != NumberProblem::none)
      return nullptr;
  }
  // A NUL here is the end of the buffer: the number may go on in the next chunk.
  if (!(*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) return nullptr;
  value = v;
  return p;
}

}  // namespace

namespace {

/// Whether the white space is found 16 bytes at a time (SSE2) rather than byte by byte (the
/// reference path, core/simd_path.hpp); the same bits either way.
bool white_space_in_vectors() {
  static const bool sse2 = simd_path() != SimdPath::reference;
  return sse2;
}

/// Bit i of `blank` and `line_break`: whether p[i] is a space or tab, or a line feed or
/// carriage return, for i < 64. Reads 64 bytes (the buffer's padding allows it).
[[gnu::always_inline]] inline void classify(const char* p, bool in_vectors, std::uint64_t& blank,
                                            std::uint64_t& line_break) {
  blank = 0;
  line_break = 0;
#ifdef KEYPOSE_WHITE_SPACE_SSE2
  if (in_vectors) {
    for (int part = 0; part < 4; ++part) {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * part));
      const __m128i b = _mm_or_si128(_mm_cmpeq_epi8(v, _mm_set1_epi8(' ')), _mm_cmpeq_epi8(v, _mm_set1_epi8('\t')));
      const __m128i n = _mm_or_si128(_mm_cmpeq_epi8(v, _mm_set1_epi8('\n')), _mm_cmpeq_epi8(v, _mm_set1_epi8('\r')));
      blank |= static_cast<std::uint64_t>(static_cast<std::uint32_t>(_mm_movemask_epi8(b))) << (16 * part);
      line_break |= static_cast<std::uint64_t>(static_cast<std::uint32_t>(_mm_movemask_epi8(n))) << (16 * part);
    }
    return;
  }
#endif
  (void)in_vectors;
  for (int i = 0; i < 64; ++i) {
    const char c = p[i];
    blank |= static_cast<std::uint64_t>(c == ' ' || c == '\t') << i;
    line_break |= static_cast<std::uint64_t>(c == '\n' || c == '\r') << i;
  }
}

/// The starts of blank-separated tokens from `p` (itself one) up to `data_end` (the buffer's
/// sentinel), from bit masks of the white space 64 bytes at a time, so that each token can be
/// parsed on its own: none waits for the one before it to find its end. Reads 64 bytes at a
/// time from before data_end (the buffer's padding allows it), never beyond.
class TokenStarts {
 public:
  TokenStarts(const char* p, const char* data_end)
      : chunk_(p), data_end_(data_end), in_vectors_(white_space_in_vectors()) {
    std::uint64_t blank = 0, line_break = 0;
    classify(chunk_, in_vectors_, blank, line_break);
    space_ = blank | line_break;
    starts_ = ~space_ & ((space_ << 1) | 1);
    if (line_break != 0) first_break_ = chunk_ + __builtin_ctzll(line_break);
  }
  /// The next token's start, or nullptr at the end of the data (the line may go on in the
  /// next chunk of the file).
  [[gnu::always_inline]] const char* next() {
    while (starts_ == 0) {
      if (chunk_ + 64 > data_end_) return nullptr;  // the next 64 bytes hold no data
      const bool space_before = (space_ >> 63) != 0;
      chunk_ += 64;
      std::uint64_t blank = 0, line_break = 0;
      classify(chunk_, in_vectors_, blank, line_break);
      space_ = blank | line_break;
      starts_ = ~space_ & ((space_ << 1) | static_cast<std::uint64_t>(space_before));
      if (first_break_ == nullptr && line_break != 0) first_break_ = chunk_ + __builtin_ctzll(line_break);
    }
    const char* const start = chunk_ + __builtin_ctzll(starts_);
    starts_ &= starts_ - 1;
    return start < data_end_ ? start : nullptr;
  }
  /// The first line break among the bytes looked at so far, or nullptr.
  [[nodiscard]] const char* first_break() const { return first_break_; }
  /// The white space after the token starting at `start` (the last from next()), or nullptr
  /// when it is not among the bytes looked at.
  [[nodiscard]] const char* end_of(const char* start) const {
    const auto offset = static_cast<unsigned>(start - chunk_);
    const std::uint64_t after = offset < 63 ? space_ >> (offset + 1) : 0;
    return after != 0 ? start + 1 + __builtin_ctzll(after) : nullptr;
  }

 private:
  const char* chunk_;
  const char* data_end_;
  bool in_vectors_;
  std::uint64_t space_ = 0, starts_ = 0;
  const char* first_break_ = nullptr;
};

}  // namespace

KEYPOSE_VECTOR_KERNEL(void, divide_each, (std::span<double> values, std::span<const double> divisors),
                      (values, divisors)) {
  double* __restrict v = values.data();
  const double* __restrict d = divisors.data();
  for (std::size_t k = 0; k < values.size(); ++k) v[k] = v[k] / d[k];
}

const char* TextScanner::numbers_on_line(const char* p, std::span<double> out, const char*& last) {
  if (divisors_.size() < out.size()) divisors_.resize(out.size());
  double* const divisors = divisors_.data();
  // The numbers' starts first (TokenStarts), then the numbers.
  last = p;
  if (out.empty()) return p;
  if (starts_.size() < out.size()) starts_.resize(out.size());
  TokenStarts tokens(p, buffer_.data() + end_);
  for (std::size_t k = 0; k < out.size(); ++k) {
    const char* const start = tokens.next();
    if (start == nullptr) return nullptr;  // the end of what is read: the line may go on
    starts_[k] = start;
  }
  const char* const first_break = tokens.first_break();
  last = starts_[out.size() - 1];
  // The line must not end before the last number (the numbers are then on several lines).
  if (first_break != nullptr && first_break < last) return nullptr;
  // All but the last (several at a time where the processor can), then the last, whose end is the line's.
  const std::size_t n = out.size();
  if (!numbers_at(std::span<const char* const>(starts_).first(n - 1), out.first(n - 1),
                  std::span<double>(divisors, n - 1))) {
    return nullptr;
  }
  const char* const end = number_at(last, out[n - 1], divisors[n - 1]);
  if (end == nullptr) return nullptr;
  divide_each(out, std::span<const double>(divisors, out.size()));
  return end;
}

bool TextScanner::numbers_on_next_line(std::span<double> out) {
  const char* line_begin = nullptr;
  int breaks = 0;
  const char* const first = past_line_breaks(line_begin, breaks);
  if (first == nullptr) return false;
  const char* last = nullptr;
  const char* const end = numbers_on_line(first, out, last);
  if (end == nullptr) return false;
  commit_line(end, line_begin, breaks, last);
  last_number_token_ = std::string_view(last, static_cast<std::size_t>(end - last));
  return true;
}

bool TextScanner::word_and_number_starts_on_next_line(std::string_view word, std::size_t count,
                                                      std::vector<const char*>& starts) {
  const char* line_begin = nullptr;
  int breaks = 0;
  const char* p = past_line_breaks(line_begin, breaks);
  const char* const data_end = buffer_.data() + end_;
  if (p == nullptr || p + word.size() > data_end || std::memcmp(p, word.data(), word.size()) != 0) return false;
  p += word.size();
  const char* last = p;
  if (count > 0) {
    if (!(*p == ' ' || *p == '\t')) return false;
    do ++p;
    while (*p == ' ' || *p == '\t');
    TokenStarts tokens(p, data_end);
    for (std::size_t k = 0; k < count; ++k) {
      last = tokens.next();
      if (last == nullptr || (tokens.first_break() != nullptr && tokens.first_break() < last)) return false;
      starts.push_back(last);
    }
    // Past the last token (its parse checks what it holds): the white space after it.
    p = tokens.end_of(last);
    if (p == nullptr) {
      p = last;
      while (!(*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r' || *p == '\0')) ++p;
    }
  }
  while (*p == ' ' || *p == '\t') ++p;
  if (!(*p == '\n' || *p == '\r')) return false;
  commit_line(p, line_begin, breaks, last);
  return true;
}

const char* TextScanner::number_at(const char* start, double& value, double& divisor) {
  const readers_detail::ShortDecimal quick = readers_detail::short_decimal(start);
  if (quick.end != nullptr) {
    value = quick.mantissa;
    divisor = quick.divisor;
    return quick.end;
  }
  divisor = 1.0;
  return other_number(start, value);
}

bool TextScanner::numbers_at(std::span<const char* const> starts, std::span<double> out,
                             std::span<double> divisors) const {
  // Eight or four at a time where the processor can (short_decimals.cpp), the rest one by one.
  const readers_detail::ShortDecimalsAtOnce& at_once = readers_detail::short_decimals_at_once();
  std::size_t k = 0;
  for (; at_once.width > 0 && k + at_once.width <= starts.size(); k += at_once.width) {
    const unsigned taken = at_once.parse(starts.data() + k, out.data() + k, divisors.data() + k);
    for (std::size_t lane = 0; lane < at_once.width; ++lane) {
      if (!((taken >> lane) & 1u) && number_at(starts[k + lane], out[k + lane], divisors[k + lane]) == nullptr)
        return false;
    }
  }
  for (; k < starts.size(); ++k) {
    if (number_at(starts[k], out[k], divisors[k]) == nullptr) return false;
  }
  return true;
}

bool TextScanner::whole_number_on_next_line(long long& number) {
  const char* line_begin = nullptr;
  int breaks = 0;
  const char* const start = past_line_breaks(line_begin, breaks);
  if (start == nullptr) return false;
  const char* p = start;
  long long n = 0;
  while (static_cast<unsigned>(*p - '0') < 10 && p - start < 18) n = n * 10 + (*p++ - '0');
  if (p == start || !(*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) return false;
  number = n;
  commit_line(p, line_begin, breaks, start);
  return true;
}

NumberProblem TextScanner::next_number_slow(double& value, int& line_breaks) {
  line_breaks = skip_space();
  const std::string_view t = token(false);
  last_number_token_ = t;
  if (t.empty()) return at_end() ? NumberProblem::end_of_input : NumberProblem::not_a_number;
  return parse_number(t, value);
}

bool TextScanner::next_number_on_line_slow(double& value, NumberProblem& problem) {
  skip_blanks();
  if (at_line_end()) return false;
  int breaks = 0;
  problem = next_number_slow(value, breaks);
  return true;
}

std::string_view TextScanner::rest_of_line() {
  mark_token();
  std::size_t start = pos_;
  for (;;) {
    const char c = buffer_[pos_];
    if (c == '\0') {
      if (pos_ == end_ && refill(start)) continue;
      break;
    }
    if (c == '\n' || c == '\r') break;
    ++pos_;
  }
  if (pos_ - start > max_token_bytes) stop_overlong(pos_ - start);
  std::size_t stop = pos_;
  while (stop > start && (buffer_[stop - 1] == ' ' || buffer_[stop - 1] == '\t')) --stop;
  return {buffer_.data() + start, stop - start};
}

SourceLocation TextScanner::location() const {
  return {name_, line_, static_cast<int>(buffer_offset_ + pos_ - line_start_ + 1)};
}

Error TextScanner::error_here(std::string message, std::string hint) const {
  if (overlong_) return *overlong_;
  return make_error(ErrorKind::bad_input, location(), std::move(message), std::move(hint));
}

Error TextScanner::error_at_token(std::string message, std::string hint) const {
  if (overlong_) return *overlong_;
  return make_error(ErrorKind::bad_input, token_location(), std::move(message), std::move(hint));
}

void TextScanner::stop_overlong(std::size_t bytes) {
  if (!overlong_) {
    overlong_ = make_error(ErrorKind::bad_input, token_location(),
                           "a word or line of more than " + grouped(max_token_bytes) + " bytes (" + grouped(bytes) +
                               " so far) without a break: no name, keyword or number is that long",
                           "is this the right file? Names may have at most " + grouped(max_name_bytes) + " bytes");
  }
  // The input ends here: nothing after the word is read.
  eof_ = true;
  end_ = pos_;
  buffer_[end_] = '\0';
}

}  // namespace keypose
