#pragma once
// printf-style formatting into a std::string, for error messages with numbers (g++ 12 has no
// std::format).

#include <string>

namespace pdk {

/// The text `format` gives with its arguments, as std::snprintf would write it.
[[gnu::format(printf, 1, 2)]] std::string formatText(const char* format, ...);

}  // namespace pdk
