#include "talus/sessions/run_event_code.hpp"

#include <charconv>
#include <system_error>

namespace talus::sessions::event_code {

std::string number_arg(double value) {
    char text[32];
    // Shortest round trip, and never the locale's decimal comma.
    const std::to_chars_result written = std::to_chars(text, text + sizeof text, value);
    return written.ec == std::errc() ? std::string(text, written.ptr) : std::string("nan");
}

}  // namespace talus::sessions::event_code
