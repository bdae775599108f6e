#pragma once
// Stalls this whole process on purpose, as a busy or descheduled host would be stalled: a child process
// stops it (SIGSTOP) for `stall` every `interval`, then lets it go on (SIGCONT), until destroyed. The child
// always lets the process go on before it looks whether it should end, so the process is never left stopped.
#include <sys/types.h>

#include <chrono>

namespace talus::testing {

class HostStaller {
  public:
    HostStaller(std::chrono::milliseconds stall, std::chrono::milliseconds interval);
    ~HostStaller();
    HostStaller(const HostStaller&) = delete;
    HostStaller& operator=(const HostStaller&) = delete;

  private:
    pid_t child_ = -1;
    int keep_going_fd_ = -1;  // closed to tell the child to end
};

}  // namespace talus::testing
