#pragma once
// Moves a clinic from its SQLite file to a PostgreSQL server: every row of every table (patients,
// assessments, plans, runs, samples, events, pain, CAIT, users, the audit trail) with its id, in one
// transaction on the server (samples by COPY), the rows of each table counted on both sides before it
// commits. The target must be empty (a new database, or one made by talus with nothing in it): a copy
// never merges two clinics. Nothing in the file changes, but for what opening it with any talus does: an
// older schema is migrated first.
#include <cstdint>
#include <string>
#include <vector>

#include "talus/sessions/store_location.hpp"

namespace talus::sessions {

struct CopiedTable {
    std::string table;
    std::int64_t rows = 0;  // in the file, and (checked) on the server
};

struct ClinicCopy {
    std::vector<CopiedTable> tables;  // in the order they were copied
    std::int64_t rows(const std::string& table) const;
};

/// Throws StoreError naming what is wrong: no file, a target that is a file, a target that is not empty
/// (what it holds), counts that differ (nothing is committed then), or the server's reason.
ClinicCopy copy_clinic(const StoreLocation& from, const StoreLocation& to);

}  // namespace talus::sessions
