#include "support/held_database.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace talus::testing {

namespace {

void run_on(PGconn* server, const std::string& sql) {
    PGresult* result = PQexec(server, sql.c_str());
    const bool ok = PQresultStatus(result) == PGRES_COMMAND_OK || PQresultStatus(result) == PGRES_TUPLES_OK;
    const std::string reason = PQresultErrorMessage(result);
    PQclear(result);
    if (!ok) {
        throw std::runtime_error("'" + sql + "' failed: " + reason);
    }
}

}  // namespace

HeldSamplesLock::HeldSamplesLock(const sessions::StoreLocation& location) {
    if (location.is_file()) {
        if (sqlite3_open(location.file().c_str(), &file_) != SQLITE_OK) {
            throw std::runtime_error("cannot open " + location.file().string());
        }
        sqlite3_busy_timeout(file_, 5000);  // the writer's own commit may hold it this instant
        if (sqlite3_exec(file_, "BEGIN EXCLUSIVE", nullptr, nullptr, nullptr) != SQLITE_OK) {
            const std::string reason = sqlite3_errmsg(file_);
            sqlite3_close(file_);
            throw std::runtime_error("cannot lock " + location.file().string() + ": " + reason);
        }
        return;
    }
    server_ = PQconnectdb(location.connection_uri().c_str());
    if (PQstatus(server_) != CONNECTION_OK) {
        const std::string reason = PQerrorMessage(server_);
        PQfinish(server_);
        throw std::runtime_error("cannot connect to lock the samples: " + reason);
    }
    run_on(server_, "BEGIN");
    run_on(server_, "LOCK TABLE samples IN ACCESS EXCLUSIVE MODE");
}

HeldSamplesLock::~HeldSamplesLock() {
    release();
}

void HeldSamplesLock::release() {
    if (file_ != nullptr) {
        sqlite3_exec(file_, "ROLLBACK", nullptr, nullptr, nullptr);
        sqlite3_close(file_);
        file_ = nullptr;
    }
    if (server_ != nullptr) {
        PQclear(PQexec(server_, "ROLLBACK"));
        PQfinish(server_);
        server_ = nullptr;
    }
}

namespace {

/// The parent of a process, from /proc/PID/stat ("pid (name) state ppid ..."); -1 when it is gone.
pid_t parent_of(pid_t pid) {
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string line;
    if (!std::getline(stat, line)) {
        return -1;
    }
    const auto name_end = line.rfind(')');  // the name may hold spaces and parentheses
    if (name_end == std::string::npos) {
        return -1;
    }
    std::istringstream rest(line.substr(name_end + 1));
    char state = 0;
    pid_t parent = -1;
    rest >> state >> parent;
    return parent;
}

/// The postmaster: the parent of the backend that serves a connection of ours.
pid_t postmaster_pid() {
    PGconn* server = PQconnectdb("");  // PGHOST, PGPORT, ... as pg_virtualenv exports them
    if (PQstatus(server) != CONNECTION_OK) {
        const std::string reason = PQerrorMessage(server);
        PQfinish(server);
        throw std::runtime_error("cannot connect to the PostgreSQL server of the environment: " + reason);
    }
    const pid_t backend = PQbackendPID(server);
    const pid_t postmaster = parent_of(backend);
    PQfinish(server);
    if (postmaster <= 1) {
        throw std::runtime_error("the PostgreSQL server's postmaster cannot be found");
    }
    return postmaster;
}

}  // namespace

FrozenPostgresServer::FrozenPostgresServer(std::chrono::seconds at_most) {
    const pid_t postmaster = postmaster_pid();
    frozen_.push_back(postmaster);
    ::kill(postmaster, SIGSTOP);  // first, so that it starts no child meanwhile
    for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
        const std::string name = entry.path().filename().string();
        if (name.find_first_not_of("0123456789") != std::string::npos) {
            continue;
        }
        const pid_t pid = static_cast<pid_t>(std::stol(name));
        if (parent_of(pid) == postmaster) {
            ::kill(pid, SIGSTOP);
            frozen_.push_back(pid);
        }
    }
    guard_ = ::fork();
    if (guard_ == 0) {
        // Only what is safe after a fork of a threaded program: sleep, kill, _exit.
        for (std::int64_t waited_ms = 0; waited_ms < at_most.count() * 1000; waited_ms += 100) {
            ::usleep(100000);
        }
        for (const pid_t pid : frozen_) {
            ::kill(pid, SIGCONT);
        }
        ::_exit(0);
    }
}

FrozenPostgresServer::~FrozenPostgresServer() {
    thaw();
}

void FrozenPostgresServer::thaw() {
    for (const pid_t pid : frozen_) {
        ::kill(pid, SIGCONT);
    }
    frozen_.clear();
    if (guard_ > 0) {
        ::kill(guard_, SIGKILL);
        ::waitpid(guard_, nullptr, 0);
        guard_ = -1;
    }
}

}  // namespace talus::testing
