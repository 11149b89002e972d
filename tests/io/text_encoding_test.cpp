// Text encodings: UTF-8 validation (overlong forms, surrogates, truncated sequences) and the two
// Windows code pages to UTF-8, byte by byte against known characters.
#include <gtest/gtest.h>

#include "core/io/text_encoding.hpp"

namespace magpend {
namespace {

TEST(TextEncoding, ValidatesUtf8) {
  EXPECT_TRUE(IsValidUtf8("Kąt ° π €"));
  const std::optional<Utf8Problem> bad = FindInvalidUtf8("K\xB9t");
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->offset, 1u);
  EXPECT_EQ(bad->byte, 0xB9);
  EXPECT_FALSE(IsValidUtf8("\xC0\xAF"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xED\xA0\x80"));      // a surrogate
  EXPECT_FALSE(IsValidUtf8("\xE2\x82"));          // truncated €
  EXPECT_FALSE(IsValidUtf8("\xF4\x90\x80\x80"));  // above U+10FFFF
  EXPECT_EQ(PrintableUtf8("K\xB9t ą"), "K\\xB9t ą");
}

TEST(TextEncoding, ConvertsWindowsCodePages) {
  // Windows-1250: ą 0xB9, ł 0xB3, Ś 0x8C, ż 0xBF, € 0x80.
  EXPECT_EQ(ToUtf8("K\xB9t \xB3 \x8C \xBF \x80", TextEncoding::kWindows1250), "Kąt ł Ś ż €");
  // Windows-1252: é 0xE9, ü 0xFC, ß 0xDF, Œ 0x8C, ° 0xB0.
  EXPECT_EQ(ToUtf8("\xE9 \xFC \xDF \x8C \xB0", TextEncoding::kWindows1252), "é ü ß Œ °");
  EXPECT_THROW(ToUtf8("\x81", TextEncoding::kWindows1252), EncodingError);
  EXPECT_THROW(ToUtf8("\xB9", TextEncoding::kUtf8), EncodingError);
  EXPECT_EQ(ToUtf8("plain", TextEncoding::kWindows1250), "plain");
  EXPECT_EQ(*ParseTextEncoding("CP1250"), TextEncoding::kWindows1250);
  EXPECT_FALSE(ParseTextEncoding("latin-2").has_value());
}

}  // namespace
}  // namespace magpend
