// Text from input files made safe for a terminal: error messages and warnings quote headers,
// keys and paths read from files, which may hold escape sequences (ESC [ ... ) that a terminal
// would obey.
#pragma once

#include <string>

namespace ppc {

// `text` with every control character except newline and tab (C0, DEL, and the UTF-8 encoded C1
// controls U+0080..U+009F) written as a visible escape: "\x1b", "\x7f", "\u009b".
std::string PrintableText(const std::string& text);

}  // namespace ppc
