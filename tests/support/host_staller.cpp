#include "support/host_staller.hpp"

#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <stdexcept>

namespace talus::testing {

namespace {

void sleep_for(std::chrono::milliseconds duration) {
    timespec rest{static_cast<time_t>(duration.count() / 1000),
                  static_cast<long>(duration.count() % 1000) * 1000000L};
    while (nanosleep(&rest, &rest) != 0) {
    }
}

/// The child: only async-signal-safe calls, since it was forked from a process with threads.
[[noreturn]] void stall_parent(pid_t parent, int end_fd, std::chrono::milliseconds stall,
                               std::chrono::milliseconds interval) {
    while (true) {
        pollfd ended{end_fd, POLLIN, 0};
        if (poll(&ended, 1, static_cast<int>(interval.count())) != 0) {
            _exit(0);  // the parent closed its end (or is gone)
        }
        kill(parent, SIGSTOP);
        sleep_for(stall);
        kill(parent, SIGCONT);
    }
}

}  // namespace

HostStaller::HostStaller(std::chrono::milliseconds stall, std::chrono::milliseconds interval) {
    int fds[2];
    if (pipe(fds) != 0) {
        throw std::runtime_error("HostStaller: no pipe");
    }
    const pid_t parent = getpid();
    child_ = fork();
    if (child_ < 0) {
        throw std::runtime_error("HostStaller: cannot fork");
    }
    if (child_ == 0) {
        close(fds[1]);
        stall_parent(parent, fds[0], stall, interval);
    }
    close(fds[0]);
    keep_going_fd_ = fds[1];
}

HostStaller::~HostStaller() {
    close(keep_going_fd_);
    int status = 0;
    while (waitpid(child_, &status, 0) < 0) {
    }
}

}  // namespace talus::testing
