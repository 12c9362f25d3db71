// A byte scanner over a text file read in fixed-size chunks into one reused buffer, so
// that a 1 GB motion costs the same memory as a 1 MB one. Tracks line and column for
// messages. Numbers are parsed with std::from_chars: locale-independent, no allocation.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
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
  /// every reader.
  NumberProblem next_number(double& value, int& line_breaks);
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
  /// Size of the input when known (files, memory), else 0.
  [[nodiscard]] std::uint64_t size_hint() const { return size_hint_; }

  [[nodiscard]] Error error_here(std::string message, std::string hint = {}) const;
  [[nodiscard]] Error error_at_token(std::string message, std::string hint = {}) const;

 private:
  TextScanner(std::string name, int fd, std::size_t chunk_bytes);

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
  std::vector<char> buffer_;  ///< Data in [0, end_), a NUL sentinel at end_.
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  std::uint64_t buffer_offset_ = 0;  ///< File offset of buffer_[0].
  std::uint64_t line_start_ = 0;     ///< File offset of the current line's first byte.
  std::uint64_t size_hint_ = 0;
  int line_ = 1;
  bool eof_ = false;
  std::string_view last_number_token_;
  int token_line_ = 1;
  int token_column_ = 1;
};

}  // namespace keypose
