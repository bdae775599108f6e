#pragma once
// Runs the built talus-cli as a child process and captures what a user would see: stdout, stderr and the
// exit status. The path comes from the TALUS_CLI compile definition (tests/cli/CMakeLists.txt).
#include <string>
#include <vector>

namespace talus::testing {

struct CliResult {
    int exit_status = -1;
    std::string out;
    std::string err;
};

/// words are passed as argv (no shell), so paths with spaces and odd characters arrive intact.
CliResult run_cli(const std::vector<std::string>& words);
/// Exit 2, nothing on stdout, and stderr naming what is wrong.
void expect_bad_input(const std::vector<std::string>& words, const std::string& named_in_message);
/// A file under the test's temporary directory with the given content; returns its path.
std::string write_temp_file(const std::string& name, const std::string& content);
/// A path under the test's temporary directory where no file is (yet): for a database the CLI creates.
std::string fresh_db(const std::string& name);

}  // namespace talus::testing
