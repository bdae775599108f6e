// Run recovery files (what a run saved outside its database): any bytes either parse or fail with a
// StoreError; a file that parses is written back by run_recovery_text to text that parses to the same
// contents, and writing those again gives the same text (the text holds every field, so equal texts are
// equal contents).
#include <cstddef>
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "fuzz_check.hpp"
#include "talus/sessions/run_recovery_contents.hpp"
#include "talus/sessions/store_error.hpp"

namespace {

using namespace talus::sessions;
constexpr std::string_view kHarness = "run_recovery";

std::optional<RunRecoveryContents> parse_or_refuse(const std::string& text) {
    std::istringstream stream(text);
    try {
        return parse_run_recovery(stream, "fuzz.recovery.jsonl");
    } catch (const StoreError& error) {
        // Every refusal names the file (and, past an empty text, the line): a message the clinician reads.
        talus::fuzz::require(
            std::string_view(error.what()).starts_with("fuzz.recovery.jsonl"), kHarness,
            [&] { return std::string("a refusal that does not name the file: ") + error.what(); });
        return std::nullopt;
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::optional<RunRecoveryContents> contents = parse_or_refuse(text);
    if (!contents) {
        return 0;
    }
    const std::string written = run_recovery_text(*contents);
    std::optional<RunRecoveryContents> reread;
    {
        std::istringstream stream(written);
        try {
            reread = parse_run_recovery(stream, "written");
        } catch (const StoreError& error) {
            talus::fuzz::fail(kHarness, std::string("run_recovery_text wrote a file the reader refuses: ") +
                                            error.what() + "\n" + written);
        }
    }
    talus::fuzz::require(reread->header == contents->header, kHarness,
                         [&] { return "the round trip changed the header:\n" + written; });
    talus::fuzz::require(reread->samples.size() == contents->samples.size() &&
                             reread->measurements.size() == contents->measurements.size() &&
                             reread->events == contents->events && reread->outcome == contents->outcome,
                         kHarness, [&] { return "the round trip changed the rows:\n" + written; });
    talus::fuzz::require(run_recovery_text(*reread) == written, kHarness, [&] {
        return "run_recovery_text wrote the re-read contents differently:\n" + written;
    });
    return 0;
}
