#include "talus/sessions/store_location.hpp"

#include <algorithm>

#include <libpq-fe.h>

#include "talus/sessions/store_error.hpp"

namespace talus::sessions {

namespace {

bool starts_with(const std::string& text, std::string_view prefix) {
    return text.compare(0, prefix.size(), prefix) == 0;
}

/// What libpq finds wrong with the URI, or empty when it parses.
std::string uri_problem(const std::string& uri) {
    char* message = nullptr;
    PQconninfoOption* options = PQconninfoParse(uri.c_str(), &message);
    std::string problem;
    if (options == nullptr) {
        problem = message != nullptr ? message : "out of memory";
        while (!problem.empty() && (problem.back() == '\n' || problem.back() == ' ')) {
            problem.pop_back();
        }
    }
    PQconninfoFree(options);
    PQfreemem(message);
    return problem;
}

}  // namespace

StoreLocation::StoreLocation(const std::filesystem::path& file)
    : backend_(StoreBackend::kSqlite), file_(file) {}

bool is_postgres_uri(const std::string& text) {
    return starts_with(text, "postgresql://") || starts_with(text, "postgres://");
}

std::string uri_without_password(const std::string& uri) {
    const std::size_t scheme_end = uri.find("://");
    if (scheme_end == std::string::npos) {
        return uri;
    }
    std::string out = uri;
    const std::size_t authority = scheme_end + 3;
    const std::size_t authority_end = std::min(out.find_first_of("/?", authority), out.size());
    // The user info ends at the last '@' of the authority; a password is what follows its first ':'.
    const std::size_t at = out.rfind('@', authority_end);
    if (at != std::string::npos && at >= authority) {
        const std::size_t colon = out.find(':', authority);
        if (colon != std::string::npos && colon < at) {
            out.erase(colon, at - colon);
        }
    }
    // And a password given as a parameter: ?password=... or &password=...
    if (const std::size_t query = out.find('?'); query != std::string::npos) {
        std::string kept;
        for (std::size_t start = query + 1; start <= out.size();) {
            const std::size_t end = std::min(out.find('&', start), out.size());
            const std::string parameter = out.substr(start, end - start);
            if (!parameter.empty() && !starts_with(parameter, "password=")) {
                kept += (kept.empty() ? "" : "&") + parameter;
            }
            start = end + 1;
        }
        out = out.substr(0, query) + (kept.empty() ? "" : "?" + kept);
    }
    return out;
}

StoreLocation StoreLocation::postgres_uri(const std::string& uri) {
    if (!is_postgres_uri(uri)) {
        throw StoreError("'" + uri_without_password(uri) +
                         "' is not a PostgreSQL URI: it must start with postgresql:// or postgres://");
    }
    if (const std::string problem = uri_problem(uri); !problem.empty()) {
        throw StoreError("the database URI '" + uri_without_password(uri) + "' is malformed: " + problem);
    }
    StoreLocation location;
    location.backend_ = StoreBackend::kPostgres;
    location.uri_ = uri;
    location.file_ = uri_without_password(uri);
    return location;
}

StoreLocation StoreLocation::parse(const std::string& text) {
    if (text.empty()) {
        throw StoreError("the database is empty: give a file path or a postgresql:// URI");
    }
    if (is_postgres_uri(text)) {
        return postgres_uri(text);
    }
    if (const std::size_t scheme = text.find("://"); scheme != std::string::npos) {
        throw StoreError("'" + uri_without_password(text) + "': talus knows no database scheme '" +
                         text.substr(0, scheme) +
                         "://' (a database is a file path or a postgresql:// or postgres:// URI)");
    }
    return StoreLocation(std::filesystem::path(text));
}

std::string StoreLocation::display() const {
    return is_file() ? file_.string() : uri_without_password(uri_);
}

}  // namespace talus::sessions
