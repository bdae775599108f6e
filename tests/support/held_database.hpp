#pragma once
// A database that holds a writer up without refusing it, as the finding of a frozen run log had it: another
// connection holding the samples table's lock in an open transaction, or a PostgreSQL server whose every
// process is stopped (a frozen machine, a cable cut without a reset). Both let go at their end, and the
// frozen server at the latest after a bound, whatever becomes of the test.
#include <sqlite3.h>
#include <sys/types.h>

#include <chrono>
#include <vector>

#include <libpq-fe.h>

#include "talus/sessions/store_location.hpp"

namespace talus::testing {

/// Another connection holding the samples in an open transaction: on SQLite the file's write lock
/// (BEGIN EXCLUSIVE), on PostgreSQL LOCK TABLE samples IN ACCESS EXCLUSIVE MODE (which even readers wait
/// for). Taken at construction (throws std::runtime_error when it cannot be), given back at release() or
/// destruction.
class HeldSamplesLock {
  public:
    explicit HeldSamplesLock(const sessions::StoreLocation& location);
    ~HeldSamplesLock();
    HeldSamplesLock(const HeldSamplesLock&) = delete;
    HeldSamplesLock& operator=(const HeldSamplesLock&) = delete;
    void release();

  private:
    sqlite3* file_ = nullptr;
    PGconn* server_ = nullptr;
};

/// The PostgreSQL server of the environment (pg_virtualenv's) with its postmaster and every child of it
/// stopped by SIGSTOP: connections stay open and nothing answers. thaw() or destruction sends SIGCONT; a
/// guard process does so after `at_most` in any case, so that a test that dies never leaves the server
/// frozen for the next. Throws std::runtime_error when the server's processes cannot be found.
class FrozenPostgresServer {
  public:
    explicit FrozenPostgresServer(std::chrono::seconds at_most = std::chrono::seconds(60));
    ~FrozenPostgresServer();
    FrozenPostgresServer(const FrozenPostgresServer&) = delete;
    FrozenPostgresServer& operator=(const FrozenPostgresServer&) = delete;
    void thaw();

  private:
    std::vector<pid_t> frozen_;
    pid_t guard_ = -1;
};

}  // namespace talus::testing
