// The text of an XML file (a URDF) as TinyXML 2.6.2 must be handed it.
//
// Why the padding: Debian's TinyXML (under urdfdom, and our own collision
// checks) reads UTF-8 in steps of the lead byte's length (TiXmlBase::GetChar
// returns p + length even when a NUL comes first). A file whose last byte is
// a lead byte of 2-4 bytes therefore steps over the terminator and goes on
// reading whatever memory follows the string (fuzz finding 17, a
// heap-buffer-overflow read under ASan; tests/fuzz/README.md). Four NULs past
// the last byte make any such step land on a NUL inside our own buffer, where
// every TinyXML loop stops. The padding is invisible to the parser: it reads
// a C string, which ends at the first NUL.
#pragma once

#include <string>

namespace eigenhand::io {

// Enough NULs after the text for TinyXML's longest UTF-8 step (4 bytes) from
// the last byte to stay inside the buffer.
constexpr std::size_t kTinyXmlPadding = 4;

// `text` followed by kTinyXmlPadding NUL bytes (std::string's own terminator
// comes after them).
std::string pad_for_tinyxml(std::string text);

// The whole file `path` (binary, as is), padded for TinyXML. Throws
// io::InputError naming the file if it does not exist, is not a regular file
// or cannot be read.
std::string read_xml_text(const std::string& path);

}  // namespace eigenhand::io
