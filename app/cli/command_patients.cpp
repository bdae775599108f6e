// TEMPORARY: replaced by the sessions/device work; must not survive into a submission.
#include "commands.hpp"
#include <ostream>

namespace talus::cli {

int run_patients(const std::vector<std::string>&, CommandContext& context) {
    context.err << "talus-cli patients: not built yet\n";
    return kBadInput;
}

}  // namespace talus::cli
