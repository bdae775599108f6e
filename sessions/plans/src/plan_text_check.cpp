#include "plan_text_check.hpp"

#include <cstdio>
#include <optional>
#include <string>
#include <string_view>

#include "talus/sessions/plan_field.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/plan_limits.hpp"

namespace talus::sessions::detail {
namespace {

enum class Lines { kOne, kMany };

/// One code point decoded at `at` (strict UTF-8: no overlong forms, no surrogates, nothing above
/// U+10FFFF) and its length; none when the bytes there are not UTF-8.
std::optional<char32_t> decode_at(std::string_view text, std::size_t at, std::size_t& length) {
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
    const unsigned char lead = byte(at);
    if (lead < 0x80) {
        length = 1;
        return lead;
    }
    char32_t minimum = 0;
    char32_t code_point = 0;
    if ((lead & 0xe0) == 0xc0) {
        length = 2, minimum = 0x80, code_point = lead & 0x1f;
    } else if ((lead & 0xf0) == 0xe0) {
        length = 3, minimum = 0x800, code_point = lead & 0x0f;
    } else if ((lead & 0xf8) == 0xf0) {
        length = 4, minimum = 0x10000, code_point = lead & 0x07;
    } else {
        return std::nullopt;
    }
    if (at + length > text.size()) {
        return std::nullopt;
    }
    for (std::size_t i = 1; i < length; ++i) {
        if ((byte(at + i) & 0xc0) != 0x80) {
            return std::nullopt;
        }
        code_point = (code_point << 6) | (byte(at + i) & 0x3f);
    }
    if (code_point < minimum || code_point > 0x10ffff || (code_point >= 0xd800 && code_point <= 0xdfff)) {
        return std::nullopt;
    }
    return code_point;
}

std::string hex(char32_t code_point) {
    char text[16];
    std::snprintf(text, sizeof text, "U+%04X", static_cast<unsigned>(code_point));
    return text;
}

/// Why the code point may not be in the text: what it is, and what follows its place in the message;
/// `what` is empty when it may be there.
struct Problem {
    std::string what;
    std::string why;
};

Problem problem_with(char32_t code_point, Lines lines) {
    const bool line_break =
        code_point == '\n' || code_point == '\r' || code_point == 0x2028 || code_point == 0x2029;
    if (lines == Lines::kMany && (code_point == '\t' || line_break)) {
        return {};
    }
    if (code_point < 0x20 || (code_point >= 0x7f && code_point <= 0x9f)) {
        return {"has a control character (" + hex(code_point) + ")", ""};
    }
    if (line_break) {
        return {"has a line break (" + hex(code_point) + ")", " (it is one line)"};
    }
    if ((code_point >= 0x202a && code_point <= 0x202e) || (code_point >= 0x2066 && code_point <= 0x2069)) {
        return {"has a bidirectional control (" + hex(code_point) + ")", ", which reorders what is shown"};
    }
    return {};
}

void check_text(const std::string& path, std::string_view text, Lines lines, std::size_t max_characters) {
    std::size_t characters = 0;
    for (std::size_t at = 0; at < text.size(); ++characters) {
        std::size_t length = 1;
        const std::optional<char32_t> code_point = decode_at(text, at, length);
        if (!code_point) {
            char byte[8];
            std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(text[at]));
            throw PlanError(path, std::string("is not valid UTF-8 (byte ") + byte + " at offset " +
                                      std::to_string(at) + ")");
        }
        if (const Problem problem = problem_with(*code_point, lines); !problem.what.empty()) {
            throw PlanError(path,
                            problem.what + " at character " + std::to_string(characters + 1) + problem.why);
        }
        at += length;
    }
    if (characters > max_characters) {
        throw PlanError(path, "is " + std::to_string(characters) + " characters long; at most " +
                                  std::to_string(max_characters));
    }
}

}  // namespace

void check_plan_text(const SessionPlan& plan) {
    check_text("name", plan.name, Lines::kOne, kMaxPlanNameCharacters);
    if (plan.patient_code) {
        check_text("patient", *plan.patient_code, Lines::kOne, kMaxPlanPatientCharacters);
    }
    check_text("source", plan.source, Lines::kMany, kMaxPlanNotesCharacters);
    check_text("notes", plan.notes, Lines::kMany, kMaxPlanNotesCharacters);
    for (std::size_t i = 0; i < plan.exercises.size(); ++i) {
        check_text(exercise_path(static_cast<int>(i)) + ".notes", plan.exercises[i].notes, Lines::kMany,
                   kMaxPlanNotesCharacters);
    }
}

}  // namespace talus::sessions::detail
