#pragma once
// One talus-cli subcommand: a function from the words after its name to an exit status.
//   0  answered
//   1  a well-formed question whose answer is no (an unreachable pose, FK without a solution, ...)
//   2  bad input; the message on stderr names what is wrong (throw UsageError or a domain error)
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace talus::cli {

enum ExitStatus : int { kAnswered = 0, kAnswerIsNo = 1, kBadInput = 2 };

struct CommandContext {
    std::ostream& out;
    std::ostream& err;
};

using CommandFunction = int (*)(const std::vector<std::string>& words, CommandContext& context);

struct Command {
    std::string_view name;
    std::string_view usage;
    CommandFunction run;
};

}  // namespace talus::cli
