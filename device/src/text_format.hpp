#pragma once
// Internal: printf-style formatting into a std::string, for the device layer's sentences with numbers at a
// fixed precision ("leg 2 at 0.351200 m, above the stroke maximum 0.350000 m"). Sized to the text, so a long
// one is never cut.
#include <cstdio>
#include <string>

namespace talus::device::detail {

template <typename... Values>
std::string format(const char* pattern, Values... values) {
    const int length = std::snprintf(nullptr, 0, pattern, values...);
    if (length <= 0) {
        return {};
    }
    std::string text(static_cast<std::size_t>(length), '\0');
    std::snprintf(text.data(), text.size() + 1, pattern, values...);
    return text;
}

}  // namespace talus::device::detail
