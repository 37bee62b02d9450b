#pragma once
// What OpenImageIO says, inside a message of versor's: one line, printable
// (its errors can quote a file's bytes), without the newlines it ends and
// joins its messages with.
#include <string>

#include "versor/base/file_access.hpp"

namespace versor::oiio::detail {

inline std::string libraryText(std::string text) {
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r' || text.back() == ' ')) text.pop_back();
    for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at + 2)) text.replace(at, 1, "; ");
    return base::printable(text, 1000);
}

}  // namespace versor::oiio::detail
