#pragma once
// The words of one talus-cli command line: "--name value" options, "--flag" switches and positionals.
// Every lookup that fails throws UsageError, which main() turns into exit status 2 with the message.
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace talus::cli {

class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class ArgumentList {
  public:
    /// flags: option names that take no value (without the leading dashes).
    ArgumentList(const std::vector<std::string>& words, const std::vector<std::string>& flags = {});

    std::optional<std::string> option(const std::string& name) const;
    std::string option_or(const std::string& name, const std::string& fallback) const;
    bool flag(const std::string& name) const;
    const std::vector<std::string>& positionals() const { return positionals_; }
    /// Throws UsageError for any option not in allowed (catches typos such as --sample for --samples).
    void allow_only(const std::vector<std::string>& allowed) const;

  private:
    std::map<std::string, std::string> options_;
    std::vector<std::string> flags_set_;
    std::vector<std::string> positionals_;
};

// The one number parser of talus-cli. A number is spelled in decimal only: an optional sign, digits, an
// optional fraction and an optional exponent ("-5", "+0.5", ".25", "2.65e-1"). Hexadecimal, inf, nan,
// surrounding space, thousands separators and empty list items are refused with a UsageError that names
// `what` (the option) and the item. Locale-independent.

/// "0.1,0.2,3" into exactly `count` finite numbers; the message names the item ("--rom: item 2 ...").
std::vector<double> parse_number_list(const std::string& text, std::size_t count, const std::string& what);
double parse_number(const std::string& text, const std::string& what);
/// A whole number in [min_value, max_value]: an optional sign and decimal digits.
long parse_integer(const std::string& text, const std::string& what, long min_value, long max_value);

}  // namespace talus::cli
