#include "keypose/readers/text_scanner.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "reader_test_support.hpp"

namespace keypose {
namespace {

TEST(ParseNumber, AcceptsAndRefuses) {
  double v = 0;
  EXPECT_EQ(parse_number("+2.5", v), NumberProblem::none);
  EXPECT_DOUBLE_EQ(v, 2.5);
  EXPECT_EQ(parse_number("-.5e1", v), NumberProblem::none);
  EXPECT_DOUBLE_EQ(v, -5.0);
  EXPECT_EQ(parse_number("+-1", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("-", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1e", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("0x10", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1.2.3", v), NumberProblem::glued);
  EXPECT_EQ(parse_number("-INF", v), NumberProblem::not_finite);
  EXPECT_EQ(parse_number("-1.#IND", v), NumberProblem::not_finite);
  EXPECT_EQ(parse_number("-1e-999", v), NumberProblem::none);
  EXPECT_TRUE(std::signbit(v));
}

TEST(ParseNumber, GivesExactlyWhatFromCharsGives) {
  // parse_number takes a fast path for plain decimals; it must agree bit for bit.
  std::mt19937_64 random(42);
  auto digits = [&](int n) {
    std::string out;
    for (int i = 0; i < n; ++i) out += static_cast<char>('0' + random() % 10);
    return out;
  };
  for (int i = 0; i < 200000; ++i) {
    std::string token = (random() % 2 ? "-" : "") + digits(static_cast<int>(random() % 12)) + "." +
                        digits(static_cast<int>(random() % 25));
    if (token == "." || token == "-.") continue;
    if (i % 7 == 0) token.erase(token.find('.'), 1);
    if (i % 3 == 0) token += (random() % 2 ? "e-" : "E+") + digits(1 + static_cast<int>(random() % 3));
    double expected = 0, got = 0;
    const auto [stop, ec] = std::from_chars(token.data(), token.data() + token.size(), expected);
    if (ec == std::errc::result_out_of_range) continue;  // overflow and underflow have their own tests
    ASSERT_EQ(ec, std::errc()) << token;
    ASSERT_EQ(stop, token.data() + token.size()) << token;
    ASSERT_EQ(parse_number(token, got), NumberProblem::none) << token;
    ASSERT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << token << " " << got << " vs " << expected;
  }
  double v = 1;
  EXPECT_EQ(parse_number("-0", v), NumberProblem::none);
  EXPECT_TRUE(std::signbit(v));
  EXPECT_EQ(parse_number("9007199254740993", v), NumberProblem::none);  // 2^53 + 1: past the fast path
  EXPECT_EQ(v, 9007199254740992.0);
  EXPECT_EQ(parse_number("5.", v), NumberProblem::none);
  EXPECT_EQ(v, 5.0);
  EXPECT_EQ(parse_number("3.64024e-015", v), NumberProblem::none);
  EXPECT_EQ(v, 3.64024e-15);
  EXPECT_EQ(parse_number("1e", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1e+", v), NumberProblem::not_a_number);
  EXPECT_EQ(parse_number("1e5.5", v), NumberProblem::glued);
}

TEST(ParseNumber, EightDigitsAtATimeGivesWhatDigitByDigitGives) {
  // parse_plain_decimal_padded (next_number's and numbers_on_next_line's fast path) against
  // parse_plain_decimal: the same value and end for every token, and nullptr alike.
  std::mt19937_64 random(11);
  const std::string alphabet = "0123456789.-+eE x";
  for (int i = 0; i < 300000; ++i) {
    std::string token;
    const int length = 1 + static_cast<int>(random() % 24);
    for (int c = 0; c < length; ++c) {
      // mostly digits, sometimes a sign, point, exponent or a stop
      const std::uint64_t r = random() % 100;
      token += r < 80 ? static_cast<char>('0' + r % 10) : alphabet[10 + r % 7];
    }
    std::string padded = token + " ";
    padded.append(16, '\0');
    double a = 0, b = 0;
    const char* x = detail::parse_plain_decimal<false>(padded.data(), nullptr, a);
    const char* y = detail::parse_plain_decimal_padded(padded.data(), b);
    ASSERT_EQ(x == nullptr, y == nullptr) << token;
    if (x == nullptr) continue;
    ASSERT_EQ(x, y) << token;
    ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0) << token;
  }
}

TEST(TextScanner, NegativeExponentsOnTheNextLineGiveWhatParseNumberGives) {
  // The short path's negative exponents ("-2.43511e-015", CMU's AMC tiny values): 1 to 4 digits
  // (4 falls back), powers up to and past 22 (past falls back), E and e, with and without a
  // point; bit for bit against parse_number.
  std::mt19937_64 random(17);
  for (int i = 0; i < 20000; ++i) {
    const std::size_t count = 1 + random() % 12;
    std::vector<std::string> tokens;
    std::string text = "x\n";
    for (std::size_t k = 0; k < count; ++k) {
      std::string token = random() % 2 == 0 ? "-" : "";
      const int whole = 1 + static_cast<int>(random() % 5), fraction = static_cast<int>(random() % 5);
      for (int c = 0; c < whole; ++c) token += static_cast<char>('0' + random() % 10);
      if (fraction > 0 || random() % 4 == 0) token += '.';
      for (int c = 0; c < fraction; ++c) token += static_cast<char>('0' + random() % 10);
      token += random() % 3 == 0 ? "E-" : "e-";
      std::string exponent = std::to_string(random() % 30);
      while (exponent.size() < 1 + random() % 4) exponent = "0" + exponent;
      tokens.push_back(token + exponent);
      text += tokens.back() + " ";
    }
    text += "\nend\n";
    auto scanner = TextScanner::from_memory(text, "t");
    ASSERT_EQ(scanner->token(), "x");
    std::vector<double> got(count);
    ASSERT_TRUE(scanner->numbers_on_next_line(got)) << text;
    for (std::size_t k = 0; k < count; ++k) {
      double want = 0;
      ASSERT_EQ(parse_number(tokens[k], want), NumberProblem::none) << tokens[k];
      ASSERT_EQ(std::memcmp(&want, &got[k], sizeof want), 0) << tokens[k];
    }
  }
}

TEST(TextScanner, NumbersOnTheNextLineGiveWhatParseNumberGives) {
  // numbers_on_next_line's short path (1 to 8 digits, one point) and its fall-backs against
  // parse_number, token by token, bit for bit; a line with a token parse_number refuses is
  // refused whole, consuming nothing. Lines of 1 to 40 tokens cross the 64-byte masks.
  std::mt19937_64 random(13);
  const std::string others = ".-+eE";
  for (int i = 0; i < 20000; ++i) {
    const std::size_t count = 1 + random() % 40;
    std::vector<std::string> tokens;
    std::string text = "x\n";
    bool all_numbers = true;
    for (std::size_t k = 0; k < count; ++k) {
      std::string token;
      if (random() % 4 == 0) token = "-";
      const int length = 1 + static_cast<int>(random() % 12);
      for (int c = 0; c < length; ++c) {
        const std::uint64_t r = random() % 100;
        token += r < 90 ? static_cast<char>('0' + r % 10) : others[r % others.size()];
      }
      double v = 0;
      all_numbers = all_numbers && parse_number(token, v) == NumberProblem::none;
      tokens.push_back(token);
      text += token + (random() % 5 == 0 ? "\t " : " ");
    }
    text += random() % 2 == 0 ? "\n" : "\r\n";
    text += "end\n";
    auto scanner = TextScanner::from_memory(text, "t");
    ASSERT_EQ(scanner->token(), "x");
    std::vector<double> got(count);
    ASSERT_EQ(scanner->numbers_on_next_line(got), all_numbers) << text;
    if (!all_numbers) {
      EXPECT_EQ(scanner->line(), 1) << text;
      continue;
    }
    for (std::size_t k = 0; k < count; ++k) {
      double want = 0;
      ASSERT_EQ(parse_number(tokens[k], want), NumberProblem::none);
      ASSERT_EQ(std::memcmp(&want, &got[k], sizeof want), 0) << tokens[k];
    }
    EXPECT_EQ(scanner->line(), 2);
    EXPECT_EQ(scanner->last_number_token(), tokens.back());
  }
}

TEST(TextScanner, NumbersOnTheNextLineTakesWholeLinesOnly) {
  auto scanner = TextScanner::from_memory("x\n1 2.5 -3\n4 5\n6\n7 8 9", "t");
  EXPECT_EQ(scanner->token(), "x");
  double v[3] = {0, 0, 0};
  ASSERT_TRUE(scanner->numbers_on_next_line(v));
  EXPECT_EQ(v[0], 1.0);
  EXPECT_EQ(v[1], 2.5);
  EXPECT_EQ(v[2], -3.0);
  EXPECT_EQ(scanner->line(), 2);
  EXPECT_FALSE(scanner->numbers_on_next_line(v));  // "4 5" has two values: nothing consumed
  int breaks = 0;
  ASSERT_EQ(scanner->next_number(v[0], breaks), NumberProblem::none);
  EXPECT_EQ(v[0], 4.0);
  EXPECT_EQ(breaks, 1);
  double w[2] = {0, 0};
  EXPECT_FALSE(scanner->numbers_on_next_line(w));  // no line break before "5"
  ASSERT_EQ(scanner->next_number(v[0], breaks), NumberProblem::none);
  EXPECT_FALSE(scanner->numbers_on_next_line(w));  // "6" then the line ends
  ASSERT_EQ(scanner->next_number(v[0], breaks), NumberProblem::none);
  EXPECT_FALSE(scanner->numbers_on_next_line(v));  // "7 8 9" ends the input: 9 may go on
  ASSERT_EQ(scanner->next_number(v[0], breaks), NumberProblem::none);
  EXPECT_EQ(v[0], 7.0);
  EXPECT_EQ(scanner->line(), 5);
}

TEST(TextScanner, LinesAndColumnsAcrossChunkBoundaries) {
  // Same answers from memory and from a file read 64 bytes at a time.
  std::string text;
  for (int i = 0; i < 200; ++i) text += "tok" + std::to_string(i) + (i % 3 == 0 ? "\r\n" : (i % 3 == 1 ? "\r" : "\n"));
  for (int feed = 0; feed < 2; ++feed) {
    std::unique_ptr<test::TempFile> keep;
    auto s = test::scanner_for(text, feed == 0 ? test::Feed::memory : test::Feed::tiny_chunks, keep);
    for (int i = 0; i < 200; ++i) {
      s->skip_space();
      EXPECT_EQ(s->token(), "tok" + std::to_string(i));
      EXPECT_EQ(s->token_location().line, i + 1);
      EXPECT_EQ(s->token_location().column, 1);
    }
    s->skip_space();
    EXPECT_TRUE(s->at_end());
  }
}

TEST(TextScanner, NextNumberCountsLineBreaks) {
  auto s = TextScanner::from_memory("1 2\n\n3", "t");
  double v = 0;
  int breaks = -1;
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::none);
  EXPECT_EQ(breaks, 0);
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::none);
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::none);
  EXPECT_EQ(breaks, 2);
  EXPECT_DOUBLE_EQ(v, 3);
  EXPECT_EQ(s->token_location().line, 3);
  EXPECT_EQ(s->next_number(v, breaks), NumberProblem::end_of_input);
}

TEST(TextScanner, MissingFileIsAnIoError) {
  auto r = TextScanner::open_file("/nonexistent/keypose.bvh");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().kind, ErrorKind::io);
}

TEST(TextScanner, RecordsLeftFollowTheRecordsReadSoFar) {
  std::string text = "header\n";
  for (int i = 0; i < 100; ++i) text += "1.5 2.5\n";
  const std::unique_ptr<TextScanner> s = TextScanner::from_memory(text, "x");
  s->rest_of_line();
  const std::uint64_t start = s->offset();
  EXPECT_FALSE(s->records_left(start, 0).has_value());  // nothing read yet: no size to go by
  std::array<double, 2> v{};
  for (int i = 0; i < 10; ++i) ASSERT_TRUE(s->numbers_on_next_line(v));
  ASSERT_TRUE(s->records_left(start, 10).has_value());
  EXPECT_NEAR(double(*s->records_left(start, 10)), 90, 1);
}

}  // namespace
}  // namespace keypose
