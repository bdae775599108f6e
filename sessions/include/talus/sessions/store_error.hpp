#pragma once
#include <stdexcept>
#include <string>

namespace talus::sessions {

/// The database cannot do what was asked: what() names the file or the record and SQLite's reason
/// ("patient code 'P-001' already exists", "talus.sqlite: schema version 7 is newer than this program's 2").
class StoreError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

}  // namespace talus::sessions
