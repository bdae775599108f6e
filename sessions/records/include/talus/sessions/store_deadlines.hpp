#pragma once
// How long a store waits for its database before a statement fails (docs/clinic-database.md#deadlines):
// a lock another connection holds, a slow server, a server that stops answering without refusing (a frozen
// process, a cable cut without a reset). A statement past its deadline fails with a StoreError like any
// refusal, so that no caller, least of all a run's sample writer, waits without limit.
#include <chrono>

namespace talus::sessions {

struct StoreDeadlines {
    /// The server's statement_timeout for the session: a statement running longer is cancelled by the
    /// server, which says so. Zero for none (a bulk copy, whose one COPY may take minutes). PostgreSQL only.
    std::chrono::milliseconds statement{15000};
    /// A statement waiting this long for a lock fails: PostgreSQL's lock_timeout (a table another session
    /// locked, a row another transaction inserts), SQLite's busy timeout (another connection's write lock).
    std::chrono::milliseconds lock{5000};
    /// The client's own bound on one wait for the server, a reply or room to send: a server that stops
    /// answering entirely is given up on after it, the connection dropped and made again before the next
    /// statement. Longer than `statement`, so that a server that still works says its own reason first.
    /// PostgreSQL only.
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
