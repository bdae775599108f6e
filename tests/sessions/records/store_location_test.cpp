// Where a database is: a file path, or a postgresql:// (postgres://) URI, decided in one place; a malformed
// URI or another scheme is refused naming what is wrong, and a password never reaches a message.
#include "talus/sessions/store_location.hpp"

#include <gtest/gtest.h>

#include "talus/sessions/store_error.hpp"

namespace talus::sessions {
namespace {

std::string refusal_of(const std::string& text) {
    try {
        StoreLocation::parse(text);
    } catch (const StoreError& error) {
        return error.what();
    }
    return "";
}

TEST(StoreLocation, APathIsAFileAndAUriIsAServer) {
    const StoreLocation file = StoreLocation::parse("/var/lib/talus/clinic.sqlite");
    EXPECT_EQ(file.backend(), StoreBackend::kSqlite);
    EXPECT_EQ(file.file(), "/var/lib/talus/clinic.sqlite");
    EXPECT_EQ(StoreLocation::parse("clinic.sqlite").backend(), StoreBackend::kSqlite);
    for (const char* uri : {"postgresql://talus@db.clinic.local:5432/clinic", "postgres://db/clinic",
                            "postgresql:///clinic?host=/run/postgresql"}) {
        const StoreLocation server = StoreLocation::parse(uri);
        EXPECT_EQ(server.backend(), StoreBackend::kPostgres) << uri;
        EXPECT_EQ(server.connection_uri(), uri);
        EXPECT_EQ(server.display(), uri);
    }
}

TEST(StoreLocation, APasswordIsNeverShown) {
    const StoreLocation server =
        StoreLocation::parse("postgresql://ana:s3cret@db:5432/clinic?sslmode=require&password=other");
    EXPECT_EQ(server.display(), "postgresql://ana@db:5432/clinic?sslmode=require");
    EXPECT_EQ(server.file().string(), server.display());
    EXPECT_EQ(uri_without_password("postgres://ana:s3cret@db/clinic"), "postgres://ana@db/clinic");
    EXPECT_EQ(uri_without_password("postgresql://db/clinic?password=x"), "postgresql://db/clinic");
    // A malformed URI is refused without its password, too.
    const std::string refused = refusal_of("postgresql://ana:s3cret@db/clinic?nonsense=1");
    EXPECT_NE(refused.find("malformed"), std::string::npos) << refused;
    EXPECT_EQ(refused.find("s3cret"), std::string::npos) << refused;
}

TEST(StoreLocation, AMalformedUriOrAnotherSchemeIsRefusedNamingWhy) {
    EXPECT_NE(refusal_of("postgresql://db/clinic?connect_timeout=1&bogus=2").find("bogus"),
              std::string::npos);
    EXPECT_NE(refusal_of("postgresql://db/clin%zzic").find("malformed"), std::string::npos);
    const std::string other = refusal_of("mysql://db/clinic");
    EXPECT_NE(other.find("no database scheme 'mysql://'"), std::string::npos) << other;
    EXPECT_NE(refusal_of("").find("give a file path or a postgresql:// URI"), std::string::npos);
}

}  // namespace
}  // namespace talus::sessions
