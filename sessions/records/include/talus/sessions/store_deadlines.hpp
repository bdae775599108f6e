#pragma once
// How long a store waits for its database before a statement fails (docs/clinic-database.md#deadlines):
// a lock another connection holds, a slow server, a server that stops answering without refusing (a frozen
// process, a cable cut without a reset). A statement past its deadline fails with a StoreError like any
// refusal, so that no caller, least of all a run's sample writer, waits without limit.
#include <chrono>

namespace talus::sessions {

struct StoreDeadlines {
    /// The server's statement_timeout for the session: a statement running longer (its rows sent
    /// included) is cancelled by the server, which says so. Zero for none (a bulk copy, whose one COPY may
    /// take minutes). PostgreSQL only.
    std::chrono::milliseconds statement{60000};
    /// A statement waiting this long for a lock fails: PostgreSQL's lock_timeout (a table another session
    /// locked, a row another transaction inserts), SQLite's busy timeout (another connection's write lock).
    std::chrono::milliseconds lock{5000};
    /// The client's own bound on one wait for the server, for a reply or for room to send: a server silent
    /// that long (a frozen process, a cable cut without a reset) is given up on, the connection dropped and
    /// made again before the next statement. A result that keeps arriving is never cut by it. PostgreSQL
    /// only.
    std::chrono::milliseconds reply{20000};
    /// Connecting, TLS and login included (libpq's connect_timeout, which a URI's own connect_timeout
    /// overrides). PostgreSQL only.
    std::chrono::seconds connect{10};

    /// What a run's sample writer affords: its rows are spooled to the recovery file meanwhile, and a
    /// commit that has not come back by then is a failure, so that the run stops safely within seconds.
    static constexpr StoreDeadlines for_run_log() {
        return StoreDeadlines{std::chrono::milliseconds(2000), std::chrono::milliseconds(1000),
                              std::chrono::milliseconds(3000), std::chrono::seconds(3)};
    }
};

}  // namespace talus::sessions
