// A console's audit witness file (clinic/audit_witness_text.hpp), which sits outside the database and may be
// damaged or edited by hand: any bytes give anchors and problems, never a crash; every problem names the file
// and its line; what was read, written back by audit_witness_text, reads back to the same anchors with no
// problem, and writing those again gives the same text.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "fuzz_check.hpp"
#include "talus/clinic/audit_witness_text.hpp"

namespace {

using namespace talus::clinic;
constexpr std::string_view kHarness = "audit_witness";

std::vector<WitnessedAnchor> parse(const std::string& text, const std::string& name,
                                   std::vector<std::string>& problems) {
    std::istringstream stream(text);
    return parse_audit_witness(stream, name, problems);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> problems;
    const std::vector<WitnessedAnchor> anchors = parse(text, "fuzz.txt", problems);
    for (const std::string& problem : problems) {
        talus::fuzz::require(problem.starts_with("fuzz.txt line ") && problem.size() < 400, kHarness, [&] {
            return "a problem that does not name the line, or holds it whole: " + problem;
        });
    }
    // The database's name as a path may be: line breaks included.
    const std::string written = audit_witness_text("/clinic\n/talus.sqlite", anchors);
    std::vector<std::string> reread_problems;
    const std::vector<WitnessedAnchor> reread = parse(written, "written", reread_problems);
    talus::fuzz::require(reread_problems.empty(), kHarness, [&] {
        return "audit_witness_text wrote a line the reader passes over: " + reread_problems.front() + "\n" +
               written;
    });
    talus::fuzz::require(reread == anchors, kHarness,
                         [&] { return "the round trip changed the anchors:\n" + written; });
    talus::fuzz::require(audit_witness_text("/clinic\n/talus.sqlite", reread) == written, kHarness,
                         [&] { return "the re-read anchors were written differently:\n" + written; });
    return 0;
}
