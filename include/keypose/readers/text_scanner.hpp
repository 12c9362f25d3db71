// A byte scanner over a text file read in fixed-size chunks into one reused buffer, so
// that a 1 GB motion costs the same memory as a 1 MB one. Tracks line and column for
// messages. Numbers are parsed with std::from_chars: locale-independent, no allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "keypose/core/error.hpp"

namespace keypose {

/// Why a token is not a number, for messages that say what is wrong.
enum class NumberProblem {
  none,
  not_a_number,   ///< "abc", "", "1e"
  glued,          ///< "0.0-7.5": two numbers without a space
  decimal_comma,  ///< "0,25"
  not_finite,     ///< "nan", "inf", "1.#QNAN"
  too_large,      ///< "1e400"
  end_of_input,   ///< No token at all: the input ended (next_number only).
};

/// Parses a whole token as a double. Accepts a leading '+', ".5", "5.", exponents in either
/// case; a value too small for a double becomes 0.
[[nodiscard]] NumberProblem parse_number(std::string_view token, double& value);
[[nodiscard]] std::string describe(NumberProblem problem, std::string_view token);

namespace detail {

/// Every 10^k with k <= 22 is a double without rounding.
inline constexpr double exact_powers_of_ten[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                                 1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

/// The common numbers of motion data, "-12.3456" or "3.64024e-015": a sign, at most 19 digits
/// and a point, maybe an exponent. Its digits form an integer m <= 2^53 and its value is
/// m * 10^k or m / 10^k with k <= 22, both exact doubles, so one correctly rounded operation
/// gives exactly what from_chars gives (Clinger's fast path). Returns where the number stops,
/// or nullptr when the text does not start with such a number (the caller then takes the
/// full path, which also reports what is wrong). `Bounded` false is for text that ends in a
/// byte that cannot continue a number (the scanner's NUL sentinel): `end` is then not checked.
template <bool Bounded = true>
inline const char* parse_plain_decimal(const char* p, const char* end, double& value) {
  auto more = [&] { return !Bounded || p != end; };
  const bool negative = more() && *p == '-';
  if (more() && (*p == '-' || *p == '+')) ++p;
  std::uint64_t mantissa = 0;
  int digits = 0, fraction_digits = 0;
  for (; more() && static_cast<unsigned>(*p - '0') < 10; ++p, ++digits) {
    mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
  }
  if (more() && *p == '.') {
    for (++p; more() && static_cast<unsigned>(*p - '0') < 10; ++p, ++digits, ++fraction_digits) {
      mantissa = mantissa * 10 + static_cast<unsigned>(*p - '0');
    }
  }
  if (digits == 0 || digits > 19 || mantissa > (std::uint64_t{1} << 53)) return nullptr;
  int exponent = -fraction_digits;
  if (more() && (*p == 'e' || *p == 'E')) {
    ++p;
    const bool negative_exponent = more() && *p == '-';
    if (more() && (*p == '-' || *p == '+')) ++p;
    int e = 0, exponent_digits = 0;
    for (; more() && static_cast<unsigned>(*p - '0') < 10 && exponent_digits < 4; ++p, ++exponent_digits)
      e = e * 10 + (*p - '0');
    if (exponent_digits == 0 || (more() && static_cast<unsigned>(*p - '0') < 10)) return nullptr;
    exponent += negative_exponent ? -e : e;
  }
  if (exponent < -22 || exponent > 22) return nullptr;
  const double m = static_cast<double>(mantissa);
  const double magnitude = exponent < 0 ? m / exact_powers_of_ten[-exponent] : m * exact_powers_of_ten[exponent];
  value = negative ? -magnitude : magnitude;
  return p;
}

/// The digits at the start of `word` (8 bytes of text, first byte lowest): how many (0 to 8)
/// and their value. Bytes after the first non-digit do not matter.
inline int leading_digits(std::uint64_t word, std::uint64_t& value) {
  // A byte is a digit when neither b + 0x46 nor b - 0x30 has its top bit set; carries and
  // borrows only run towards later bytes, so the flags up to the first non-digit are exact.
  const std::uint64_t flags = ((word + 0x4646464646464646ull) | (word - 0x3030303030303030ull)) & 0x8080808080808080ull;
  const int count = flags == 0 ? 8 : __builtin_ctzll(flags) / 8;
  if (count == 0) {
    value = 0;
    return 0;
  }
  // Right-align the digits (the first one highest), then add them up in pairs, fours and
  // eights with three multiplications (as fast_float does).
  std::uint64_t v = (word - 0x3030303030303030ull) << (8 * (8 - count));
  v = (v * 10) + (v >> 8);
  v = (((v & 0x000000FF000000FFull) * (100 + (1000000ull << 32))) +
       (((v >> 16) & 0x000000FF000000FFull) * (1 + (10000ull << 32)))) >>
      32;
  value = static_cast<std::uint32_t>(v);
  return count;
}

/// 10^k for k <= 8, as integers.
inline constexpr std::uint64_t integer_powers_of_ten[] = {1,      10,      100,      1000,     10000,
                                                          100000, 1000000, 10000000, 100000000};

/// A run of digits taken 8 at a time into `mantissa` (times 10 per digit, plus the digit) and
/// counted into `digits`; stops early, returning false, once there are more than 19.
inline bool digit_run(const char*& p, std::uint64_t& mantissa, int& digits) {
  for (;;) {
    std::uint64_t word = 0;
    std::memcpy(&word, p, 8);
    std::uint64_t value = 0;
    const int count = leading_digits(word, value);
    if (digits + count > 19) return false;
    mantissa = mantissa * integer_powers_of_ten[count] + value;
    digits += count;
    p += count;
    if (count < 8) return true;
  }
}

/// parse_plain_decimal<false> for text that can be read 8 bytes past any byte up to and
/// including its terminator (the scanner's buffer has that padding): the same value and end,
/// or nullptr alike, with the digits taken 8 at a time instead of one by one.
inline const char* parse_plain_decimal_padded(const char* start, double& value) {
  const char* p = start;
  const bool negative = *p == '-';
  if (*p == '-' || *p == '+') ++p;
  std::uint64_t mantissa = 0;
  int digits = 0;
  if (!digit_run(p, mantissa, digits)) return nullptr;
  int fraction_digits = 0;
  if (*p == '.') {
    ++p;
    const int whole = digits;
    if (!digit_run(p, mantissa, digits)) return nullptr;
    fraction_digits = digits - whole;
  }
  if (digits == 0 || mantissa > (std::uint64_t{1} << 53)) return nullptr;
  int exponent = -fraction_digits;
  if (*p == 'e' || *p == 'E') {
    ++p;
    const bool negative_exponent = *p == '-';
    if (*p == '-' || *p == '+') ++p;
    int e = 0, exponent_digits = 0;
    for (; static_cast<unsigned>(*p - '0') < 10 && exponent_digits < 4; ++p, ++exponent_digits) e = e * 10 + (*p - '0');
    if (exponent_digits == 0 || static_cast<unsigned>(*p - '0') < 10) return nullptr;
    exponent += negative_exponent ? -e : e;
  }
  if (exponent < -22 || exponent > 22) return nullptr;
  const double m = static_cast<double>(mantissa);
  const double magnitude = exponent < 0 ? m / exact_powers_of_ten[-exponent] : m * exact_powers_of_ten[exponent];
  value = negative ? -magnitude : magnitude;
  return p;
}

}  // namespace detail

/// values[k] /= divisors[k], all at once, as wide as the processor allows (AVX-512 or AVX2,
/// chosen at load time; a division is correctly rounded at any width): the short decimals'
/// divisions of a line or a frame. Precondition: divisors.size() >= values.size().
void divide_each(std::span<double> values, std::span<const double> divisors);

class TextScanner {
 public:
  /// Opens a file. Fails with ErrorKind::io when it cannot be opened.
  [[nodiscard]] static Result<std::unique_ptr<TextScanner>> open_file(const std::string& path,
                                                                      std::size_t chunk_bytes = 1 << 18);
  /// Scans text held in memory (tests, fuzzing). `name` is used in messages.
  [[nodiscard]] static std::unique_ptr<TextScanner> from_memory(std::string_view text, std::string name);

  ~TextScanner();
  TextScanner(const TextScanner&) = delete;
  TextScanner& operator=(const TextScanner&) = delete;

  /// Checks the start of the file: refuses empty files, UTF-16/32 and binary data;
  /// skips a UTF-8 byte order mark.
  [[nodiscard]] Status check_text_start();

  /// Skips white space (space, tab, CR, LF, VT, FF); returns the number of line breaks
  /// crossed (CRLF, LF and lone CR each count once).
  int skip_space();
  /// Skips spaces and tabs only, staying on the line.
  void skip_blanks();
  /// Skips to the start of the next line (or the end of the file).
  void skip_line();

  /// The next byte, or -1 at the end of the file. Does not consume it.
  [[nodiscard]] int peek();
  void advance() { ++pos_; }
  [[nodiscard]] bool at_end();
  /// True at a line break or the end of the file (after skip_blanks()).
  [[nodiscard]] bool at_line_end();

  /// A run of non-space bytes; with `braces`, '{' and '}' end a token and are a token
  /// on their own. The view is valid until the next call. Empty at the end of the file.
  std::string_view token(bool braces = false);
  /// skip_space(), then the next token parsed as a number. `line_breaks` receives the
  /// breaks skipped before it; token_location() points at the token. The hot loop of
  /// every reader: plain decimals inside the buffer take an inline fast path.
  NumberProblem next_number(double& value, int& line_breaks) {
    if (fast_number(true, value, line_breaks)) return NumberProblem::none;
    return next_number_slow(value, line_breaks);
  }
  /// skip_blanks(), then the next token on this line parsed as a number (`problem` says
  /// what is wrong with it). Returns false, at the line break, when the line or the input
  /// ends before another token.
  bool next_number_on_line(double& value, NumberProblem& problem) {
    int breaks = 0;
    if (fast_number(false, value, breaks)) {
      problem = NumberProblem::none;
      return true;
    }
    return next_number_on_line_slow(value, problem);
  }
  /// A reader's frame on one line, fast: line breaks (at least one) and blanks, then
  /// `out.size()` plain decimals (as next_number's fast path takes them) separated by spaces
  /// or tabs, all on that line and inside the buffer, the last followed by white space.
  /// Returns false, having changed nothing, for anything else: the reader then reads the
  /// frame number by number, with its checks and messages.
  bool numbers_on_next_line(std::span<double> out);

  /// Where the scanner is, to go back to when a reader's fast path gives up half way. Only the
  /// fast paths (numbers_on_next_line, word_and_number_starts_on_next_line,
  /// whole_number_on_next_line) may run between mark() and restore(): they never refill.
  struct Mark {
    std::size_t pos = 0;
    int line = 1;
    std::uint64_t line_start = 0;
  };
  [[nodiscard]] Mark mark() const { return {pos_, line_, line_start_}; }
  void restore(const Mark& m) {
    pos_ = m.pos;
    line_ = m.line;
    line_start_ = m.line_start;
  }
  /// Fast path: line breaks (at least one) and blanks, then exactly `word`, blanks, then
  /// `count` tokens separated by blanks, then nothing but blanks up to the line break, all
  /// inside the buffer: their starts are appended to `starts` (valid until a refill), for
  /// numbers_at() to parse, a whole frame of lines at once. Returns false, having changed
  /// nothing but perhaps `starts`, for anything else.
  bool word_and_number_starts_on_next_line(std::string_view word, std::size_t count, std::vector<const char*>& starts);
  /// The numbers at `starts` (from word_and_number_starts_on_next_line) as numbers_on_next_line
  /// takes them, the divisions left to the caller: each value is out[k] / divisors[k] (a
  /// correctly rounded division, as numbers_on_next_line makes it), so that a reader can divide
  /// a whole frame's values at once. False when one is not such a number followed by white
  /// space. Precondition: out and divisors have starts.size() values.
  [[nodiscard]] bool numbers_at(std::span<const char* const> starts, std::span<double> out,
                                std::span<double> divisors) const;
  /// Fast path: line breaks (at least one) and blanks, then a whole number of digits only
  /// (at most 18) followed by white space. Returns false, having changed nothing, otherwise.
  /// token_line() and token_column() say where it is.
  bool whole_number_on_next_line(long long& number);
  [[nodiscard]] int token_line() const { return token_line_; }
  [[nodiscard]] int token_column() const { return token_column_; }

  /// The token next_number() last looked at; valid until the next call.
  [[nodiscard]] std::string_view last_number_token() const { return last_number_token_; }

  /// The rest of the current line without its line break, trailing blanks removed.
  /// The line break is not consumed.
  std::string_view rest_of_line();

  /// Location of the next byte.
  [[nodiscard]] SourceLocation location() const;
  /// Location where the last token() or rest_of_line() began.
  [[nodiscard]] SourceLocation token_location() const { return {name_, token_line_, token_column_}; }
  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] int line() const { return line_; }
  /// Bytes consumed so far.
  [[nodiscard]] std::uint64_t offset() const { return buffer_offset_ + pos_; }
  /// How many more records of the mean size of the `records` read since offset `since` the
  /// input holds, when its size is known (a regular file, a text in memory): a hint for
  /// reserving memory, never a count to trust.
  [[nodiscard]] std::optional<std::size_t> records_left(std::uint64_t since, std::size_t records) const;

  /// Errors at the next byte and at the last token. Once the scanner has met a word or line
  /// longer than max_token_bytes (core/limits.hpp), both give that instead: the input ended there.
  [[nodiscard]] Error error_here(std::string message, std::string hint = {}) const;
  [[nodiscard]] Error error_at_token(std::string message, std::string hint = {}) const;
  /// The overlong word or line that ended the input early, if there was one: a reader that
  /// reaches the end without an error of its own returns this.
  [[nodiscard]] const std::optional<Error>& overlong() const { return overlong_; }

 private:
  TextScanner(std::string name, int fd, std::size_t chunk_bytes);

  /// The fast path of next_number: white space (line breaks too when `cross_lines`), then a
  /// plain decimal followed by white space, all inside the buffer. Returns false, having
  /// changed nothing, for anything else.
  bool fast_number(bool cross_lines, double& value, int& line_breaks) {
    const char* const base = buffer_.data();
    const char* p = base + pos_;
    int breaks = 0;
    const char* line_begin = nullptr;
    for (;;) {
      const char c = *p;
      if (c == ' ' || c == '\t') {
        ++p;
      } else if (cross_lines && (c == '\n' || (c == '\r' && p[1] == '\n'))) {
        p += c == '\n' ? 1 : 2;
        ++breaks;
        line_begin = p;
      } else {
        break;
      }
    }
    const char* const start = p;
    double v = 0;
    p = detail::parse_plain_decimal_padded(start, v);
    // A NUL here is the end of the buffer: the token may go on in the next chunk.
    if (p == nullptr || !(*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) return false;
    value = v;
    if (breaks > 0) {
      line_ += breaks;
      line_start_ = buffer_offset_ + static_cast<std::uint64_t>(line_begin - base);
    }
    token_line_ = line_;
    token_column_ = static_cast<int>(buffer_offset_ + static_cast<std::uint64_t>(start - base) - line_start_ + 1);
    last_number_token_ = std::string_view(start, static_cast<std::size_t>(p - start));
    pos_ = static_cast<std::size_t>(p - base);
    line_breaks = breaks;
    return true;
  }
  NumberProblem next_number_slow(double& value, int& line_breaks);
  /// numbers_on_next_line's parse of `out.size()` numbers from `p` on one line (blanks
  /// between them); the end, or nullptr. `last` is where the last number starts.
  const char* numbers_on_line(const char* p, std::span<double> out, const char*& last);
  /// The number at `start` as out / divisor (numbers_at's parse of one): the white space after
  /// it, or nullptr when it is not a number followed by white space inside the buffer.
  static const char* number_at(const char* start, double& value, double& divisor);
  /// Line breaks (at least one, "\n" or "\r\n") and blanks from pos_: the first byte after
  /// them, or nullptr when there is no line break; `line_begin` and `breaks` say where the
  /// last line starts and how many there were.
  const char* past_line_breaks(const char*& line_begin, int& breaks) const;
  void commit_line(const char* p, const char* line_begin, int breaks, const char* token) {
    const char* const base = buffer_.data();
    line_ += breaks;
    line_start_ = buffer_offset_ + static_cast<std::uint64_t>(line_begin - base);
    token_line_ = line_;
    token_column_ = static_cast<int>(buffer_offset_ + static_cast<std::uint64_t>(token - base) - line_start_ + 1);
    pos_ = static_cast<std::size_t>(p - base);
  }
  bool next_number_on_line_slow(double& value, NumberProblem& problem);
  /// Records the overlong word or line and ends the input at pos_.
  void stop_overlong(std::size_t bytes);

  /// Reads more input, keeping bytes from `keep_from` on. Returns false when nothing more came.
  bool refill(std::size_t& keep_from);
  void new_line() {
    ++line_;
    line_start_ = buffer_offset_ + pos_;
  }
  void mark_token() {
    token_line_ = line_;
    token_column_ = static_cast<int>(buffer_offset_ + pos_ - line_start_ + 1);
  }

  std::string name_;
  int fd_ = -1;
  std::optional<std::uint64_t> size_;  ///< The input's bytes, when known.
  /// Bytes after the sentinel that may be read (parse_plain_decimal_padded reads 8 at a time,
  /// numbers_on_line 64).
  static constexpr std::size_t padding = 64;
  std::vector<char> buffer_;         ///< Data in [0, end_), a NUL sentinel at end_, then `padding` bytes.
  std::vector<double> divisors_;     ///< numbers_on_line's divisors of the numbers of a line.
  std::vector<const char*> starts_;  ///< numbers_on_line's starts of the numbers of a line.
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t buffer_offset_ = 0;  ///< File offset of buffer_[0].
  std::uint64_t line_start_ = 0;     ///< File offset of the current line's first byte.
  int line_ = 1;
  bool eof_ = false;
  std::string_view last_number_token_;
  int token_line_ = 1;
  int token_column_ = 1;
  std::optional<Error> overlong_;
};

}  // namespace keypose
