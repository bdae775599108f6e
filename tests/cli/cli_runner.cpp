#include "cli_runner.hpp"

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include <gtest/gtest.h>

namespace talus::testing {
namespace {

std::string read_all(const std::filesystem::path& file) {
    std::ifstream stream(file);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

std::filesystem::path temp_dir() {
    static const std::filesystem::path dir = [] {
        std::string pattern = (std::filesystem::temp_directory_path() / "talus-cli-test-XXXXXX").string();
        if (mkdtemp(pattern.data()) == nullptr) {
            throw std::runtime_error("mkdtemp failed");
        }
        return std::filesystem::path(pattern);
    }();
    return dir;
}

}  // namespace

std::string write_temp_file(const std::string& name, const std::string& content) {
    const auto path = temp_dir() / name;
    std::ofstream(path) << content;
    return path.string();
}

std::string fresh_db(const std::string& name) {
    const auto path = temp_dir() / name;
    std::filesystem::remove(path);
    return path.string();
}

CliResult run_cli(const std::vector<std::string>& words) {
    static int counter = 0;
    const auto out_file = temp_dir() / ("out-" + std::to_string(++counter));
    const auto err_file = temp_dir() / ("err-" + std::to_string(counter));
    const pid_t child = fork();
    if (child == 0) {
        const int out = open(out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        const int err = open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        // No terminal and nothing to read: what a script or CI gives talus-cli (a password prompt refuses).
        const int in = open("/dev/null", O_RDONLY);
        dup2(in, STDIN_FILENO);
        dup2(out, STDOUT_FILENO);
        dup2(err, STDERR_FILENO);
        std::vector<char*> argv{const_cast<char*>(TALUS_CLI)};
        for (const auto& word : words) {
            argv.push_back(const_cast<char*>(word.c_str()));
        }
        argv.push_back(nullptr);
        execv(TALUS_CLI, argv.data());
        _exit(127);
    }
    int status = 0;
    waitpid(child, &status, 0);
    CliResult result;
    result.exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    result.out = read_all(out_file);
    result.err = read_all(err_file);
    return result;
}

void expect_bad_input(const std::vector<std::string>& words, const std::string& named_in_message) {
    const CliResult result = run_cli(words);
    EXPECT_EQ(result.exit_status, 2) << result.err;
    EXPECT_NE(result.err.find(named_in_message), std::string::npos)
        << "stderr should name '" << named_in_message << "', got: " << result.err;
    EXPECT_TRUE(result.out.empty()) << result.out;
}

}  // namespace talus::testing
