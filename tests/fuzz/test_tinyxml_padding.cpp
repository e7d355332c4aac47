// Fuzz finding 17 (tests/fuzz/README.md): TinyXML 2.6.2 steps over the
// terminating NUL when the text ends in a UTF-8 lead byte, and reads on into
// whatever follows the string. io::pad_for_tinyxml keeps that step inside the
// buffer. Both halves are shown on text we own, so what TinyXML reads past the
// NUL is known bytes instead of another allocation.
#include <gtest/gtest.h>
#include <tinyxml.h>

#include <string>

#include "lib/io/xml_text.hpp"

using namespace eigenhand;

namespace {

// Parses `buffer` as TinyXML does a URDF (a C string, UTF-8 declared); the
// value of a's first attribute, whole (NULs included), or nullptr.
const std::string* attribute_b(TiXmlDocument& doc, const std::string& buffer) {
  doc.Parse(buffer.c_str(), nullptr, TIXML_ENCODING_UTF8);
  const TiXmlElement* a = doc.FirstChildElement("a");
  const TiXmlAttribute* b = a ? a->FirstAttribute() : nullptr;
  return b ? &b->ValueStr() : nullptr;
}

}  // namespace

TEST(TinyXmlPadding, UnpaddedTextIsReadPastItsTerminator) {
  // The premise: "\xDD" leads a 2-byte character; GetChar returns p + 2, one
  // past the NUL, so the attribute takes the NUL and the 'c' after it, and the
  // element closes with the bytes after the terminator: the text alone is an
  // unterminated attribute (the padded test below). If Debian's TinyXML ever
  // stops doing this, this test fails and the padding may go.
  const std::string text = "<a b=\"\xDD";
  const std::string after = "c\"/>";
  TiXmlDocument doc;
  const std::string* b = attribute_b(doc, text + '\0' + after);
  ASSERT_FALSE(doc.Error()) << doc.ErrorDesc();
  ASSERT_NE(b, nullptr);
  EXPECT_EQ(*b, std::string("\xDD\0c", 3));
}

TEST(TinyXmlPadding, PaddedTextStopsInsideTheBuffer) {
  // Four-byte lead bytes (0xF0-0xF4) step furthest: 3 past the NUL after them.
  for (const char lead : {'\xC3', '\xDD', '\xE2', '\xF0', '\xF4'}) {
    const std::string text = std::string("<a b=\"") + lead;
    const std::string padded = io::pad_for_tinyxml(text);
    ASSERT_EQ(padded.size(), text.size() + io::kTinyXmlPadding);
    TiXmlDocument doc;
    // The bytes after the padding would close the element if TinyXML reached them.
    const std::string* b = attribute_b(doc, padded + "c\"/>");
    EXPECT_TRUE(doc.Error()) << "lead byte " << int(static_cast<unsigned char>(lead)) << ": parsed '" << (b ? *b : "") << "'";
    EXPECT_EQ(b, nullptr) << "lead byte " << int(static_cast<unsigned char>(lead));
  }
}

TEST(TinyXmlPadding, PaddingDoesNotChangeWhatAWholeFileParsesTo) {
  const std::string text = "<?xml version=\"1.0\" encoding=\"UTF-8\"?><a b=\"\xC3\xA9t\xC3\xA9\"/>";
  TiXmlDocument plain, padded;
  const std::string* b1 = attribute_b(plain, text);
  const std::string* b2 = attribute_b(padded, io::pad_for_tinyxml(text));
  ASSERT_TRUE(b1 && b2);
  EXPECT_FALSE(plain.Error() || padded.Error());
  EXPECT_EQ(*b1, *b2);
  EXPECT_EQ(*b2, "\xC3\xA9t\xC3\xA9");
}
