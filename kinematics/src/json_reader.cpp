#include "talus/kinematics/json_reader.hpp"

#include <cstdint>
#include <cstdio>
#include <new>
#include <optional>
#include <sstream>
#include <vector>

namespace talus::kinematics {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxShownBytes = 60;

/// Line and column (both from 1) of a byte offset, for messages.
std::string where(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1;
    std::size_t line_start = 0;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            line_start = i + 1;
        }
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(offset - line_start + 1);
}

/// The length of the UTF-8 sequence starting at text[i] when it is well formed (RFC 3629: no overlong
/// forms, no surrogates, nothing above U+10FFFF), otherwise nothing.
std::optional<std::size_t> utf8_sequence(std::string_view text, std::size_t i) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    const unsigned char lead = byte(i);
    if (lead < 0x80) {
        return 1;
    }
    std::size_t length = 0;
    unsigned char low = 0x80;
    unsigned char high = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        low = lead == 0xE0 ? 0xA0 : 0x80;   // no overlong three-byte forms
        high = lead == 0xED ? 0x9F : 0xBF;  // no UTF-16 surrogates
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        low = lead == 0xF0 ? 0x90 : 0x80;   // no overlong four-byte forms
        high = lead == 0xF4 ? 0x8F : 0xBF;  // nothing above U+10FFFF
    } else {
        return std::nullopt;
    }
    if (i + length > text.size() || byte(i + 1) < low || byte(i + 1) > high) {
        return std::nullopt;
    }
    for (std::size_t k = 2; k < length; ++k) {
        if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) {
            return std::nullopt;
        }
    }
    return length;
}

/// UTF-8 (RFC 3629) without NUL bytes: nlohmann would take a NUL for the end of the text and read no
/// further, and no JSON text contains one.
void require_utf8(std::string_view text) {
    for (std::size_t i = 0; i < text.size();) {
        if (text[i] == '\0') {
            throw JsonReadError(
                "", "not valid JSON at " + where(text, i) + ": a NUL byte (a JSON text never contains one)");
        }
        const std::optional<std::size_t> length = utf8_sequence(text, i);
        if (!length) {
            std::ostringstream message;
            message << "not valid UTF-8: byte " << i << " (" << where(text, i) << ") is 0x" << std::hex
                    << static_cast<int>(static_cast<unsigned char>(text[i]))
                    << ", which does not begin or continue a character; save the file as UTF-8";
            throw JsonReadError("", message.str());
        }
        i += *length;
    }
}

}  // namespace

std::string json_text_excerpt(std::string_view text) {
    std::string shown;
    std::size_t i = 0;
    for (; i < text.size() && shown.size() < kMaxShownBytes; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x20 || c == 0x7F) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
            shown += escaped;
        } else {
            shown += static_cast<char>(c);
        }
    }
    if (i < text.size()) {
        // Cut on a character boundary: drop a multi-byte character the cut left incomplete.
        std::size_t lead = shown.size();
        while (lead > 0 && (static_cast<unsigned char>(shown[lead - 1]) & 0xC0) == 0x80) {
            --lead;
        }
        if (lead > 0 && static_cast<unsigned char>(shown[lead - 1]) >= 0xC0) {
            const auto first = static_cast<unsigned char>(shown[lead - 1]);
            const std::size_t length = first >= 0xF0 ? 4 : first >= 0xE0 ? 3 : 2;
            if (shown.size() - (lead - 1) < length) {
                shown.resize(lead - 1);
            }
        }
        shown += "...";
    }
    return shown;
}

namespace {

bool is_letter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z');
}

/// Whether text[at] lies inside a string (after an opening quote that no quote has closed).
bool inside_string(std::string_view text, std::size_t at) {
    bool in_string = false;
    for (std::size_t i = 0; i < at && i < text.size(); ++i) {
        if (in_string && text[i] == '\\') {
            ++i;  // whatever is escaped cannot close the string
        } else if (text[i] == '"') {
            in_string = !in_string;
        }
    }
    return in_string;
}

/// Why nlohmann's lexer or parser stopped, in our words, from the text where it stopped (at is the byte it
/// read last) and its error's number.
std::string syntax_problem(std::string_view text, std::size_t at, int error_id) {
    if (error_id == 406) {
        return "a number too large for a double (beyond +/-1.8e308)";
    }
    if (at >= text.size()) {
        return "the text ends before the JSON value does";
    }
    if (inside_string(text, at)) {
        return "a malformed string (a raw control character, an unknown escape such as \\q, or a lone "
               "UTF-16 surrogate)";
    }
    // A word JSON does not know: the letters at the fault, or just before it ("tru}").
    std::size_t begin = at;
    if (!is_letter(text[begin]) && begin > 0 && is_letter(text[begin - 1])) {
        --begin;
    }
    if (is_letter(text[begin])) {
        std::size_t end = begin;
        while (begin > 0 && is_letter(text[begin - 1])) {
            --begin;
        }
        while (end < text.size() && is_letter(text[end])) {
            ++end;
        }
        return "an unknown word '" + json_text_excerpt(text.substr(begin, end - begin)) +
               "' (JSON knows only true, false and null; strings need double quotes)";
    }
    const char previous = at > 0 ? text[at - 1] : ' ';
    if ((previous >= '0' && previous <= '9') || previous == '-' || previous == '.' || previous == '+') {
        return "a malformed number (no leading zeros, no '+', digits after '-', '.' and 'e')";
    }
    const std::size_t length = utf8_sequence(text, at).value_or(1);
    return "unexpected '" + json_text_excerpt(text.substr(at, length)) + "'";
}

/// Builds the document from nlohmann's SAX events, refusing what the plain parser would accept silently.
class StrictBuilder {
  public:
    StrictBuilder(std::string_view text, const JsonLimits& limits) : text_(text), limits_(limits) {}

    json take() { return std::move(root_); }
    const std::optional<JsonReadError>& error() const { return error_; }

    bool null() { return put(json(nullptr)); }
    bool boolean(bool value) { return put(json(value)); }
    bool number_integer(json::number_integer_t value) { return put(json(value)); }
    bool number_unsigned(json::number_unsigned_t value) { return put(json(value)); }
    bool number_float(json::number_float_t value, const json::string_t&) { return put(json(value)); }
    bool string(json::string_t& value) { return put(json(std::move(value))); }
    bool binary(json::binary_t&) { return fail("", "binary values are not JSON"); }

    bool start_object(std::size_t) { return open(json::object()); }
    bool end_object() { return close(); }
    bool start_array(std::size_t) { return open(json::array()); }
    bool end_array() { return close(); }

    bool key(json::string_t& key) {
        Level& level = levels_.back();
        if (level.container->contains(key)) {
            return fail(json_member_path(level.path, json_text_excerpt(key)),
                        "appears twice in the same object (the second value would silently replace the "
                        "first)");
        }
        level.key = std::move(key);
        return true;
    }

    bool parse_error(std::size_t position, const std::string&, const json::exception& error) {
        // position counts the bytes read, the faulty one included.
        const std::size_t at = position == 0 ? 0 : position - 1;
        return fail("", "not valid JSON at " + where(text_, at) + ": " + syntax_problem(text_, at, error.id));
    }

  private:
    struct Level {
        json* container;
        std::string path;  // of the container
        std::string key;   // objects: the member being read
    };

    bool fail(std::string path, const std::string& message) {
        if (!error_) {
            error_.emplace(std::move(path), message);
        }
        return false;
    }

    std::string child_path() const {
        if (levels_.empty()) {
            return "";
        }
        const Level& level = levels_.back();
        if (level.container->is_object()) {
            return json_member_path(level.path, json_text_excerpt(level.key));
        }
        return level.path + "[" + std::to_string(level.container->size()) + "]";
    }

    /// Places a value where the document is being read; nullptr when a bound is broken.
    json* place(json&& value) {
        if (++values_ > limits_.max_values) {
            fail("", "has more than " + std::to_string(limits_.max_values) +
                         " values (arrays, objects, numbers, strings...); that is not a file this program "
                         "wrote or a person could check");
            return nullptr;
        }
        if (levels_.empty()) {
            root_ = std::move(value);
            return &root_;
        }
        Level& level = levels_.back();
        if (level.container->is_object()) {
            json& member = (*level.container)[level.key];
            member = std::move(value);
            return &member;
        }
        level.container->push_back(std::move(value));
        return &level.container->back();
    }

    bool put(json&& value) { return place(std::move(value)) != nullptr; }

    bool open(json&& container) {
        if (static_cast<int>(levels_.size()) >= limits_.max_depth) {
            return fail("", "nested deeper than " + std::to_string(limits_.max_depth) +
                                " levels of arrays and objects");
        }
        std::string path = child_path();
        json* placed = place(std::move(container));
        if (placed == nullptr) {
            return false;
        }
        levels_.push_back({placed, std::move(path), {}});
        return true;
    }

    bool close() {
        levels_.pop_back();
        return true;
    }

    std::string_view text_;
    JsonLimits limits_;
    json root_;
    std::vector<Level> levels_;
    std::size_t values_ = 0;
    std::optional<JsonReadError> error_;
};

}  // namespace

std::string json_member_path(const std::string& object_path, const std::string& key) {
    return object_path.empty() ? key : object_path + "." + key;
}

nlohmann::json parse_strict(std::string_view text, const JsonLimits& limits) {
    if (text.size() > limits.max_bytes) {
        throw JsonReadError("", "is " + std::to_string(text.size()) + " bytes long, more than the " +
                                    std::to_string(limits.max_bytes) + " bytes such a file may have");
    }
    require_utf8(text);
    try {
        StrictBuilder builder(text, limits);
        const bool parsed = json::sax_parse(text.begin(), text.end(), &builder);
        if (!parsed) {
            if (builder.error()) {
                throw *builder.error();
            }
            throw JsonReadError("", "not valid JSON");
        }
        return builder.take();
    } catch (const JsonReadError&) {
        throw;
    } catch (const std::bad_alloc&) {
        throw JsonReadError("", "too large to read into memory");
    } catch (const std::exception&) {
        // Nothing else is expected from the SAX interface; whatever it is, its words are not ours.
        throw JsonReadError("", "not valid JSON");
    }
}

std::string describe_json_value(const nlohmann::json& value) {
    switch (value.type()) {
        case json::value_t::null:
            return "null";
        case json::value_t::boolean:
            return value.get<bool>() ? "true" : "false";
        case json::value_t::number_integer:
        case json::value_t::number_unsigned:
        case json::value_t::number_float:
            return "the number " + value.dump();
        case json::value_t::string:
            return "the string \"" + json_text_excerpt(value.get_ref<const std::string&>()) + "\"";
        case json::value_t::array:
            return value.empty() ? "an empty array"
                                 : "an array of " + std::to_string(value.size()) +
                                       (value.size() == 1 ? " value" : " values");
        case json::value_t::object:
            return value.empty() ? "an empty object"
                                 : "an object of " + std::to_string(value.size()) +
                                       (value.size() == 1 ? " member" : " members");
        default:
            return "a value of another kind";
    }
}

}  // namespace talus::kinematics
