// The one number parser (core/io/number.hpp): what is a number and what is not, against the
// values strtod gives for the same digits, and the reasons readers tell apart.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "core/io/number.hpp"

namespace magpend {
namespace {

TEST(Number, ReadsDecimalAndScientificNotationAsStrtodDoes) {
  for (const char* s : {"0", "-0", "1", "-2.5", ".5", "5.", "1e3", "1E-3", "-.5e+3", "12345678.9",
                        "4.9406564584124654e-324", "1.7976931348623157e308", "0.1"}) {
    const std::optional<double> v = ParseNumber(s);
    ASSERT_TRUE(v.has_value()) << s;
    EXPECT_EQ(*v, std::strtod(s, nullptr)) << s;
  }
}

TEST(Number, RefusesWhatStrtodWouldAccept) {
  for (const char* s : {" 1", "1 ", "+1", "0x10", "0x1p3", "1,5", "", "-", ".", "e3", "1e", "1e+",
                        "--1", "1..2", "1e3.5", "١"}) {
    NumberError why = NumberError::kOutOfRange;
    EXPECT_FALSE(ParseNumber(s, &why).has_value()) << s;
    EXPECT_EQ(why, NumberError::kNotANumber) << s;
  }
}

TEST(Number, TellsNonFiniteAndOutOfRangeApart) {
  for (const char* s : {"nan", "NaN", "inf", "-inf", "Infinity"}) {
    NumberError why = NumberError::kNotANumber;
    EXPECT_FALSE(ParseNumber(s, &why).has_value()) << s;
    EXPECT_EQ(why, NumberError::kNotFinite) << s;
  }
  for (const char* s : {"1e999", "-1e400", "1e-400"}) {
    NumberError why = NumberError::kNotANumber;
    EXPECT_FALSE(ParseNumber(s, &why).has_value()) << s;
    EXPECT_EQ(why, NumberError::kOutOfRange) << s;
  }
}

TEST(Number, PrefixStopsWhereTheNumberEnds) {
  NumberPrefix p = ParseNumberPrefix("2.5*pi");
  EXPECT_EQ(p.value, 2.5);
  EXPECT_EQ(p.length, 3u);
  p = ParseNumberPrefix("1e-3)");
  EXPECT_EQ(p.value, 1e-3);
  EXPECT_EQ(p.length, 4u);
  EXPECT_EQ(ParseNumberPrefix("2e").length, 1u);  // the 'e' is not an exponent
  EXPECT_EQ(ParseNumberPrefix("0x10").length, 1u);
  EXPECT_EQ(ParseNumberPrefix("inf").length, 0u);
  EXPECT_EQ(ParseNumberPrefix("pi").length, 0u);
  p = ParseNumberPrefix("1e999+1");
  EXPECT_TRUE(p.out_of_range);
  EXPECT_EQ(p.length, 5u);
}

}  // namespace
}  // namespace magpend
