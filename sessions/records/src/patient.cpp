#include "talus/sessions/patient.hpp"

#include <cstdio>

#include "case_folding.hpp"
#include "utf8_text.hpp"

namespace talus::sessions {
namespace {

using detail::decode_utf8_at;

bool is_space(char32_t c) {
    return c == ' ' || (c >= '\t' && c <= '\r') || c == 0x85 || c == 0xA0 || c == 0x1680 ||
           (c >= 0x2000 && c <= 0x200A) || c == 0x2028 || c == 0x2029 || c == 0x202F || c == 0x205F ||
           c == 0x3000 || c == 0xFEFF;
}

bool is_control(char32_t c) {
    return c < 0x20 || (c >= 0x7F && c <= 0x9F);
}

/// Characters that show nothing, or reorder what is shown: a code that holds one looks like another code.
bool is_invisible(char32_t c) {
    return c == 0xAD || (c >= 0x200B && c <= 0x200F) || (c >= 0x202A && c <= 0x202E) ||
           (c >= 0x2060 && c <= 0x206F) || c == 0xFEFF || (c >= 0xFFF9 && c <= 0xFFFB) ||
           (c >= 0xFDD0 && c <= 0xFDEF) || (c & 0xFFFE) == 0xFFFE || (c >= 0xE0000 && c <= 0xE007F);
}

std::string code_point_name(char32_t c) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(c));
    return text;
}

}  // namespace

std::string_view side_name(Side side) {
    return kinematics::kFootSideNames.name(side);
}

std::optional<Side> side_from_name(std::string_view name) {
    return kinematics::kFootSideNames.from_name(name);
}

std::string trimmed_patient_code(std::string_view code) {
    std::size_t begin = 0;
    std::size_t end = code.size();
    // From the front, character by character; bytes that are not UTF-8 stop the trimming.
    while (begin < end) {
        const auto character = decode_utf8_at(code, begin);
        if (!character.valid || !is_space(character.code_point)) {
            break;
        }
        begin += character.length;
    }
    // From the back: find the start of the last character by skipping continuation bytes.
    while (end > begin) {
        std::size_t start = end - 1;
        while (start > begin && (static_cast<unsigned char>(code[start]) & 0xC0) == 0x80) {
            --start;
        }
        const auto character = decode_utf8_at(code, start);
        if (!character.valid || start + character.length != end || !is_space(character.code_point)) {
            break;
        }
        end = start;
    }
    return std::string(code.substr(begin, end - begin));
}

std::optional<std::string> patient_code_problem(std::string_view code) {
    if (code.empty()) {
        return "is empty";
    }
    if (const auto offset = detail::first_invalid_utf8(code)) {
        char byte[8];
        std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(code[*offset]));
        return std::string("is not valid UTF-8 (byte ") + byte + " at offset " + std::to_string(*offset) +
               ")";
    }
    std::size_t position = 0;
    for (std::size_t at = 0; at < code.size(); ++position) {
        const auto character = decode_utf8_at(code, at);
        const char32_t c = character.code_point;
        const std::string where =
            " (" + code_point_name(c) + ") at character " + std::to_string(position + 1);
        if (is_control(c)) {
            return "has a control character" + where;
        }
        if (is_invisible(c)) {
            return "has an invisible character" + where;
        }
        if (c != ' ' && is_space(c)) {
            return "has a space other than a plain one" + where;
        }
        if (c == detail::kReplacementCharacter) {
            return "has a replacement character" + where + ", the mark of text that was not UTF-8";
        }
        at += character.length;
    }
    if (position > kPatientCodeMaxCharacters) {
        return "is " + std::to_string(position) + " characters long; a code has at most " +
               std::to_string(kPatientCodeMaxCharacters);
    }
    return std::nullopt;
}

std::string patient_code_key(std::string_view code) {
    return detail::fold_case(trimmed_patient_code(code));
}

std::optional<std::string> ankle_axis_height_problem(double height_m) {
    if (!(height_m > 0.0 && height_m <= kAnkleAxisHeightMax_m)) {
        char text[120];
        std::snprintf(text, sizeof text,
                      "must be more than 0 cm and at most %.0f cm above the foot plate, got %g cm",
                      kAnkleAxisHeightMax_m * 100.0, height_m * 100.0);
        return std::string(text);
    }
    return std::nullopt;
}

}  // namespace talus::sessions
