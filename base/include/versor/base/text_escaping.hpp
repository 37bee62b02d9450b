#pragma once
// Text from anywhere (a scene's names, a golden's metadata, a path) made safe
// to put into HTML, XML 1.0 or a JSON string: one function per language.
#include <string>
#include <string_view>

namespace versor::base {

/// Text for an HTML page, in an element or a quoted attribute: first made
/// visible (printable(): controls, C1 controls, U+FFFE/U+FFFF and bytes that
/// are not UTF-8 become \xNN), then &, <, >, " and ' as entities. The result
/// is also well-formed XML 1.0 text: xmlEscaped(printable(text)) is the same.
std::string htmlEscaped(std::string_view text);

/// Text for XML 1.0, in an element or a quoted attribute: &, <, >, " and '
/// as entities; C0 controls but tab and newline (XML 1.0 holds none of them
/// but CR, and a CR would read back as a newline) and DEL (which XML 1.0
/// discourages) replaced by U+FFFD. Other bytes, UTF-8 or not, are kept.
std::string xmlEscaped(std::string_view text);

/// The inside of a JSON string (RFC 8259 section 7), without its quotes:
/// " and \ preceded by a backslash, C0 controls as \u00xx (lowercase hex),
/// and every other byte (DEL, UTF-8, stray bytes) kept as it is.
std::string jsonEscaped(std::string_view text);

}  // namespace versor::base
