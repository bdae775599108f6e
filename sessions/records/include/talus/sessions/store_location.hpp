#pragma once
// Where a clinic's database is: an SQLite file on this PC, or a PostgreSQL server named by a libpq connection
// URI ("postgresql://user@host:5432/clinic", or "postgres://..."). parse() is the one place a --db value or
// the Settings field becomes one or the other; display() is what every message shows (a URI without its
// password, which is never shown, logged or written into a file).
#include <filesystem>
#include <string>

namespace talus::sessions {

enum class StoreBackend { kSqlite, kPostgres };

class StoreLocation {
  public:
    /// A file (implicit, so that every caller that opened a path still does).
    StoreLocation(const std::filesystem::path& file);  // NOLINT(google-explicit-constructor)
    /// Text, as parse() reads it: a path, or a URI (implicit, so that text from an option or a setting
    /// opens either).
    StoreLocation(const std::string& text) : StoreLocation(parse(text)) {}  // NOLINT
    StoreLocation(const char* text) : StoreLocation(parse(text)) {}         // NOLINT

    /// A file path, or a URI with the scheme postgresql:// or postgres://. Throws StoreError naming what is
    /// wrong with a malformed URI, another scheme ("mysql://...") or an empty text.
    static StoreLocation parse(const std::string& text);
    /// A URI, checked as parse() checks it.
    static StoreLocation postgres_uri(const std::string& uri);

    StoreBackend backend() const { return backend_; }
    bool is_file() const { return backend_ == StoreBackend::kSqlite; }
    /// The file (for a URI: display(), as a path, for messages only).
    const std::filesystem::path& file() const { return file_; }
    /// The URI as given, password included: for the connection only, never for a message.
    const std::string& connection_uri() const { return uri_; }
    /// The file, or the URI without its password (user info and any password= parameter).
    std::string display() const;

  private:
    StoreLocation() = default;
    StoreBackend backend_ = StoreBackend::kSqlite;
    std::filesystem::path file_;
    std::string uri_;
};

/// True for text that starts with postgresql:// or postgres://.
bool is_postgres_uri(const std::string& text);
/// The URI with any password taken out: "postgresql://anna:secret@host/db" -> "postgresql://anna@host/db".
std::string uri_without_password(const std::string& uri);

}  // namespace talus::sessions
