#pragma once
// What every harness does when its oracle sees a wrong answer: say what is wrong and abort, so that libFuzzer
// saves the input as a crash and the replay driver names the corpus file. Not assert(): the replay build is
// RelWithDebInfo, where NDEBUG would silence it.
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace talus::fuzz {

[[noreturn]] inline void fail(std::string_view harness, const std::string& what) {
    std::fprintf(stderr, "%.*s: %s\n", static_cast<int>(harness.size()), harness.data(), what.c_str());
    std::abort();
}

/// what() makes the message only when the check fails: the checks run millions of times, the messages once.
template <class What>
void require(bool condition, std::string_view harness, What&& what) {
    if (!condition) {
        fail(harness, std::string(what()));
    }
}

/// Bytes as a C-like literal, so that a control character or a lone UTF-8 byte in a report can be seen.
inline std::string quoted(std::string_view bytes) {
    std::string out = "\"";
    for (const char c : bytes) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte == '"' || byte == '\\') {
            out += '\\';
            out += c;
        } else if (byte >= 0x20 && byte < 0x7F) {
            out += c;
        } else {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02X", byte);
            out += escaped;
        }
    }
    return out + "\"";
}

/// Library text that must never reach a user: a parser's message that contains it wraps an exception raw.
inline bool has_raw_library_text(std::string_view message) {
    for (const std::string_view raw : {"[json.exception", "bad_alloc", "vector::", "basic_string", "_M_"}) {
        if (message.find(raw) != std::string_view::npos) {
            return true;
        }
    }
    return false;
}

}  // namespace talus::fuzz
