#include "pseudo_terminal.hpp"

#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace talus::devsim {

namespace {

[[noreturn]] void fail(const char* call) {
    throw std::runtime_error(std::string(call) + ": " + std::strerror(errno));
}

}  // namespace

PseudoTerminal::PseudoTerminal() {
    master_fd_ = posix_openpt(O_RDWR | O_NOCTTY);
    if (master_fd_ < 0) {
        fail("posix_openpt");
    }
    if (grantpt(master_fd_) != 0 || unlockpt(master_fd_) != 0) {
        close();
        fail("grantpt/unlockpt");
    }
    const char* name = ptsname(master_fd_);
    if (name == nullptr) {
        close();
        fail("ptsname");
    }
    slave_path_ = name;
    slave_fd_ = ::open(name, O_RDWR | O_NOCTTY);
    if (slave_fd_ < 0) {
        close();
        fail("open slave");
    }
    termios mode{};
    if (tcgetattr(slave_fd_, &mode) != 0) {
        close();
        fail("tcgetattr");
    }
    cfmakeraw(&mode);
    if (tcsetattr(slave_fd_, TCSANOW, &mode) != 0) {
        close();
        fail("tcsetattr");
    }
    const int flags = fcntl(master_fd_, F_GETFL);
    fcntl(master_fd_, F_SETFL, flags | O_NONBLOCK);
}

PseudoTerminal::~PseudoTerminal() {
    close();
}

void PseudoTerminal::close() {
    if (slave_fd_ >= 0) {
        ::close(slave_fd_);
        slave_fd_ = -1;
    }
    if (master_fd_ >= 0) {
        ::close(master_fd_);
        master_fd_ = -1;
    }
}

}  // namespace talus::devsim
