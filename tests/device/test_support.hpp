#pragma once
// What the device tests share: the default device, a short plan, a scratch database with one patient, and
// the children (talus-devsim, talus-cli) that the end-to-end tests start.
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/session_store.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::device::testing {

kinematics::DeviceProfile default_profile();
kinematics::Mechanism default_mechanism();
/// Dorsiflexion from -10 to 15 degrees and back, `repetitions` times, at 20 deg/s: about 3 s per repetition.
sessions::SessionPlan short_plan(int repetitions = 1, double rate_hz = 100.0);

/// A fresh database in a fresh directory with patient "P-1" and one run begun for it.
class ScratchRun {
  public:
    explicit ScratchRun(const std::string& name);
    ~ScratchRun();
    const std::filesystem::path& database() const { return database_; }
    const std::filesystem::path& directory() const { return directory_; }
    sessions::SessionStore& store() { return *store_; }
    std::int64_t run_id() const { return run_id_; }
    std::int64_t patient_id() const { return patient_id_; }
    sessions::SampleWriter& writer() { return *writer_; }
    /// Closes the writer (everything committed) and returns the store to read back.
    sessions::SessionStore& finish();

  private:
    std::filesystem::path directory_;
    std::filesystem::path database_;
    std::unique_ptr<sessions::SessionStore> store_;
    std::int64_t patient_id_ = 0;
    std::int64_t run_id_ = 0;
    std::unique_ptr<sessions::SampleWriter> writer_;
};

/// A child process with its stdout on a pipe; killed (SIGTERM) and reaped when destroyed.
class Child {
  public:
    Child(const std::string& program, const std::vector<std::string>& arguments,
          const std::filesystem::path& log);
    ~Child();
    /// One line of the child's stdout (without "\n"), waiting up to timeout_ms; "" on timeout or EOF.
    std::string read_line(int timeout_ms = 5000);
    /// Everything left on stdout until EOF.
    std::string read_rest();
    void signal(int number);
    /// Waits for the exit; returns the exit status, or 128 + signal.
    int wait();
    /// Waits up to timeout for the exit: the status as wait() gives it, or nothing while it still runs.
    std::optional<int> wait_for(std::chrono::milliseconds timeout);
    pid_t pid() const { return pid_; }

  private:
    pid_t pid_ = -1;
    int stdout_fd_ = -1;
    bool reaped_ = false;
    int status_ = 0;
    std::string buffered_;
};

/// talus-devsim with these extra arguments; returns the child and fills pty with the path it printed.
std::unique_ptr<Child> start_devsim(const std::vector<std::string>& arguments,
                                    const std::filesystem::path& log, std::string& pty);

}  // namespace talus::device::testing
