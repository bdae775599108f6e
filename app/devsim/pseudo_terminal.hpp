#pragma once
// The device end of a pseudo-terminal (posix_openpt): the host opens slave_path() as though it were a
// serial port. The slave end is kept open here too, in raw mode, so that the master never sees a hangup
// between two host connections and nothing the device writes is echoed back to it.
#include <string>

namespace talus::devsim {

class PseudoTerminal {
  public:
    /// Throws std::runtime_error naming the call that failed.
    PseudoTerminal();
    ~PseudoTerminal();
    PseudoTerminal(const PseudoTerminal&) = delete;
    PseudoTerminal& operator=(const PseudoTerminal&) = delete;

    int master_fd() const { return master_fd_; }
    const std::string& slave_path() const { return slave_path_; }
    /// Closes both ends: the host sees the device go away.
    void close();

  private:
    int master_fd_ = -1;
    int slave_fd_ = -1;
    std::string slave_path_;
};

}  // namespace talus::devsim
