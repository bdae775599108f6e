#include "schema.hpp"

#include <cstdio>
#include <map>
#include <random>

#include "statement.hpp"
#include "talus/sessions/patient.hpp"
#include "utf8_text.hpp"

namespace talus::sessions::detail {

void fill_patient_code_keys(Connection& db, std::vector<std::string>& notes) {
    struct Row {
        std::int64_t id;
        std::string code;
    };
    std::vector<Row> rows;
    {
        Statement select(db, "SELECT id, code FROM patients ORDER BY id");
        while (select.step()) {
            rows.push_back({select.integer(0), select.raw_text(1)});
        }
    }
    std::map<std::string, const Row*> first_with_key;
    Statement update(db, "UPDATE patients SET code_key = ?2 WHERE id = ?1");
    for (const Row& row : rows) {
        // Keyed by the code as it is shown (bytes that are not UTF-8 as U+FFFD), so that it can be found by
        // what a user sees.
        std::string key = patient_code_key(with_replacement_characters(row.code));
        const auto [first, inserted] = first_with_key.emplace(key, &row);
        if (!inserted) {
            // A control character cannot be part of any code written from now on, so this key is the
            // later patient's alone and the earlier one keeps the plain key.
            key += "\x1f" + std::to_string(row.id);
            notes.push_back("patients " + printable_quote(first->second->code) + " (id " +
                            std::to_string(first->second->id) + ") and " + printable_quote(row.code) +
                            " (id " + std::to_string(row.id) +
                            ") have codes that differ only in case; both are kept, but one should be renamed "
                            "(talus-cli patients rename --code OLD --to NEW)");
        }
        update.bind(1, row.id).bind(2, key);
        update.run();
    }
    execute(db, "CREATE UNIQUE INDEX patients_by_code_key ON patients(code_key)");
}

void fill_database_identity(Connection& db, std::vector<std::string>& /*notes*/) {
    // Not a secret: an id that tells one database from another, so that a recovery file made for one is
    // never imported into another. 128 bits from the system's entropy, as hex.
    std::random_device entropy;
    std::string id;
    for (int word = 0; word < 4; ++word) {
        char hex[9];
        std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(entropy()));
        id += hex;
    }
    Statement insert(db, "INSERT INTO talus_meta (key, value) VALUES (?1, ?2)");
    insert.bind(1, std::string(kDatabaseIdKey)).bind(2, id);
    insert.run();
    Statement users(db, "SELECT count(*) FROM users");
    if (users.step() && users.integer(0) > 0) {
        insert.bind(1, std::string(kAccountsSealKey)).bind(2, std::string(kAccountsSealPending));
        insert.run();
    }
}

}  // namespace talus::sessions::detail
