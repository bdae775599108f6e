#include "argument_list.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <sstream>
#include <string_view>

namespace talus::cli {

ArgumentList::ArgumentList(const std::vector<std::string>& words, const std::vector<std::string>& flags) {
    for (std::size_t i = 0; i < words.size(); ++i) {
        const std::string& word = words[i];
        if (word.rfind("--", 0) != 0 || word.size() == 2) {
            positionals_.push_back(word);
            continue;
        }
        std::string name = word.substr(2);
        if (const auto eq = name.find('='); eq != std::string::npos) {
            options_[name.substr(0, eq)] = name.substr(eq + 1);
            continue;
        }
        if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
            flags_set_.push_back(name);
            continue;
        }
        if (i + 1 >= words.size()) {
            throw UsageError("option --" + name + " needs a value");
        }
        options_[name] = words[++i];
    }
}

std::optional<std::string> ArgumentList::option(const std::string& name) const {
    const auto found = options_.find(name);
    if (found == options_.end()) {
        return std::nullopt;
    }
    return found->second;
}

std::string ArgumentList::option_or(const std::string& name, const std::string& fallback) const {
    return option(name).value_or(fallback);
}

bool ArgumentList::flag(const std::string& name) const {
    return std::find(flags_set_.begin(), flags_set_.end(), name) != flags_set_.end();
}

void ArgumentList::allow_only(const std::vector<std::string>& allowed) const {
    auto check = [&](const std::string& name) {
        if (std::find(allowed.begin(), allowed.end(), name) == allowed.end()) {
            throw UsageError("unknown option --" + name);
        }
    };
    for (const auto& [name, value] : options_) {
        check(name);
    }
    for (const auto& name : flags_set_) {
        check(name);
    }
}

namespace {

bool is_digit(char c) {
    return c >= '0' && c <= '9';
}

/// How many decimal digits start at `at`.
std::size_t digits_at(std::string_view text, std::size_t at) {
    std::size_t end = at;
    while (end < text.size() && is_digit(text[end])) {
        ++end;
    }
    return end - at;
}

/// [+-] digits [. [digits]] | [+-] . digits, then an optional [eE] [+-] digits: the only spelling accepted,
/// so that hexadecimal ("0x10"), inf, nan and surrounding space never pass for a number.
bool is_decimal(std::string_view text) {
    std::size_t at = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
    const std::size_t whole = digits_at(text, at);
    at += whole;
    std::size_t fraction = 0;
    if (at < text.size() && text[at] == '.') {
        fraction = digits_at(text, at + 1);
        at += 1 + fraction;
    }
    if (whole == 0 && fraction == 0) {
        return false;
    }
    if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
        ++at;
        if (at < text.size() && (text[at] == '+' || text[at] == '-')) {
            ++at;
        }
        const std::size_t exponent = digits_at(text, at);
        if (exponent == 0) {
            return false;
        }
        at += exponent;
    }
    return at == text.size();
}

bool is_whole(std::string_view text) {
    const std::size_t sign = (!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0;
    const std::size_t digits = digits_at(text, sign);
    return digits > 0 && sign + digits == text.size();
}

/// inf, infinity, nan, nan(...) in any case and with a sign: what strtod would have read as non-finite.
bool names_a_non_finite(std::string_view text) {
    std::string word;
    for (const char c : text.substr((!text.empty() && (text[0] == '+' || text[0] == '-')) ? 1 : 0)) {
        word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    }
    return word == "inf" || word == "infinity" || word.rfind("nan", 0) == 0;
}

/// from_chars reads neither a leading '+' nor, for a number, depends on the locale (strtod does, and
/// QCoreApplication sets it from the environment).
std::string_view without_plus(std::string_view text) {
    return !text.empty() && text[0] == '+' ? text.substr(1) : text;
}

constexpr const char* kDecimalOnly =
    "(decimal only: an optional sign, digits, an optional fraction and exponent)";

}  // namespace

double parse_number(const std::string& text, const std::string& what) {
    if (text.empty()) {
        throw UsageError(what + ": the number is empty");
    }
    if (names_a_non_finite(text)) {
        throw UsageError(what + ": '" + text + "' is not a finite number");
    }
    if (!is_decimal(text)) {
        throw UsageError(what + ": '" + text + "' is not a number " + kDecimalOnly);
    }
    const std::string_view digits = without_plus(text);
    double value = 0.0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) {
        throw UsageError(what + ": '" + text + "' is out of range (too large or too close to zero)");
    }
    if (error != std::errc() || end != digits.data() + digits.size() || !std::isfinite(value)) {
        throw UsageError(what + ": '" + text + "' is not a number " + kDecimalOnly);
    }
    return value;
}

long parse_integer(const std::string& text, const std::string& what, long min_value, long max_value) {
    if (text.empty()) {
        throw UsageError(what + ": the number is empty");
    }
    if (!is_whole(text)) {
        throw UsageError(what + ": '" + text +
                         "' is not a whole number (decimal digits with an optional sign)");
    }
    const std::string_view digits = without_plus(text);
    long value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error == std::errc::result_out_of_range) {
        throw UsageError(what + ": '" + text + "' is out of range");
    }
    if (error != std::errc() || end != digits.data() + digits.size()) {
        throw UsageError(what + ": '" + text + "' is not a whole number");
    }
    if (value < min_value || value > max_value) {
        std::ostringstream message;
        message << what << ": " << value << " is outside " << min_value << ".." << max_value;
        throw UsageError(message.str());
    }
    return value;
}

std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& what) {
    if (text.empty()) {
        throw UsageError(what + ": the list is empty (expected " + std::to_string(count) +
                         " comma-separated numbers)");
    }
    std::vector<double> values;
    std::size_t begin = 0;
    for (std::size_t item = 1;; ++item) {
        const std::size_t comma = text.find(',', begin);
        const std::string word =
            text.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        const std::string where = what + ": item " + std::to_string(item);
        if (word.empty()) {
            throw UsageError(where + " is empty in '" + text + "'");
        }
        values.push_back(parse_number(word, where));
        if (comma == std::string::npos) {
            break;
        }
        begin = comma + 1;
    }
    if (values.size() != count) {
        std::ostringstream message;
        message << what << ": expected " << count << " comma-separated numbers, got " << values.size()
                << " in '" << text << "'";
        throw UsageError(message.str());
    }
    return values;
}

}  // namespace talus::cli
