#include "argument_list.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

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

double parse_number(const std::string& text, const std::string& what) {
    errno = 0;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
        throw UsageError(what + ": '" + text + "' is not a number");
    }
    if (!std::isfinite(value)) {
        throw UsageError(what + ": '" + text + "' is not a finite number");
    }
    return value;
}

long parse_integer(const std::string& text, const std::string& what, long min_value, long max_value) {
    errno = 0;
    char* end = nullptr;
    const long value = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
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
    std::vector<double> values;
    std::string item;
    std::istringstream stream(text);
    while (std::getline(stream, item, ',')) {
        values.push_back(parse_number(item, what));
    }
    if (!text.empty() && text.back() == ',') {
        throw UsageError(what + ": trailing comma in '" + text + "'");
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
