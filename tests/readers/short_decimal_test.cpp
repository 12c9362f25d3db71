// The eight- and four-at-a-time parses of short decimals (AVX-512, AVX2) against the one-at-a-time one, on
// generated numbers of every shape near the fast path's limits: what it takes it must take
// with the same bits, and it must take everything short_decimal takes without an exponent.
#include "short_decimal.hpp"

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace keypose::readers_detail {
namespace {

std::string random_token(std::mt19937& random) {
  std::uniform_int_distribution<int> pick(0, 99), digit(0, 9);
  std::string t;
  if (pick(random) < 40) t += '-';
  if (pick(random) < 3) t += '+';
  const int whole = pick(random) < 80 ? 1 + pick(random) % 4 : pick(random) % 10;
  for (int i = 0; i < whole; ++i) t += static_cast<char>('0' + digit(random));
  if (pick(random) < 75) {
    t += '.';
    const int fraction = pick(random) < 80 ? pick(random) % 7 : pick(random) % 11;
    for (int i = 0; i < fraction; ++i) t += static_cast<char>('0' + digit(random));
  }
  const int e = pick(random);
  if (e < 8)
    t += "e-0" + std::to_string(digit(random)) + std::to_string(digit(random));
  else if (e < 12)
    t += "E-" + std::to_string(1 + digit(random));
  else if (e < 14)
    t += "e+5";
  else if (e < 15)
    t += '.';
  return t;
}

const char* random_end(std::mt19937& random) {
  static const char* const ends[] = {" ", " ", " ", "\t", "\n", "\r\n", ",", "x", "", "-"};
  return ends[std::uniform_int_distribution<int>(0, 9)(random)];
}

/// short_decimals_x8 or _x4 against short_decimal, `width` numbers to a call.
void check_against_one_at_a_time(unsigned width, unsigned (*parse)(const char* const*, double*, double*)) {
  std::mt19937 random(11);
  std::size_t taken_total = 0, without_exponent = 0;
  for (int round = 0; round < 20000; ++round) {
    std::string text;
    std::vector<std::size_t> at;
    for (unsigned k = 0; k < width; ++k) {
      at.push_back(text.size());
      text += random_token(random);
      text += random_end(random);
      if (k + 1 == width && round % 3 == 0) text.resize(text.size() - 1);  // some end right at the data's end
    }
    std::vector<char> buffer(text.begin(), text.end());
    buffer.resize(buffer.size() + 80, '\0');  // the scanner's sentinel and padding
    const char* starts[8];
    for (unsigned k = 0; k < width; ++k) starts[k] = buffer.data() + at[k];
    double mantissas[8], divisors[8];
    const unsigned taken = parse(starts, mantissas, divisors);
    EXPECT_EQ(taken >> width, 0u);
    for (unsigned k = 0; k < width; ++k) {
      const ShortDecimal one = short_decimal(starts[k]);
      const std::string token(starts[k], std::strcspn(starts[k], " \t\r\n"));
      if ((taken >> k) & 1u) {
        ++taken_total;
        ASSERT_NE(one.end, nullptr) << "'" << token << "' taken eight at a time only";
        EXPECT_EQ(std::memcmp(&one.mantissa, &mantissas[k], sizeof(double)), 0) << token;
        EXPECT_EQ(std::memcmp(&one.divisor, &divisors[k], sizeof(double)), 0) << token;
      } else if (one.end != nullptr && token.find_first_of("eE") == std::string::npos) {
        ADD_FAILURE() << "'" << token << "' left to one at a time";
      }
      if (one.end != nullptr && token.find_first_of("eE") == std::string::npos) ++without_exponent;
    }
  }
  EXPECT_EQ(taken_total, without_exponent);
  EXPECT_GT(taken_total, 6000u * width);  // the generator reaches the fast path often
}

TEST(ShortDecimals, EightAtATimeAreOneAtATimeBitForBit) {
  if (!have_short_decimals_x8()) GTEST_SKIP() << "no AVX-512 F/BW/DQ/CD here";
  check_against_one_at_a_time(8, short_decimals_x8);
}

TEST(ShortDecimals, FourAtATimeAreOneAtATimeBitForBit) {
  if (!have_short_decimals_x4()) GTEST_SKIP() << "no AVX2 here";
  check_against_one_at_a_time(4, short_decimals_x4);
}

}  // namespace
}  // namespace keypose::readers_detail
