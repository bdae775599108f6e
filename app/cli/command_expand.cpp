// TEMPORARY: replaced by the sessions/device work; must not survive into a submission.
#include "commands.hpp"
#include <ostream>

namespace talus::cli {

int run_expand(const std::vector<std::string>&, CommandContext& context) {
    context.err << "talus-cli expand: not built yet\n";
    return kBadInput;
}

}  // namespace talus::cli
