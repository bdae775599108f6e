#include "support/store_fixtures.hpp"

#include <sqlite3.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <stdexcept>

#include "schema.hpp"
#include "support/plans.hpp"
#include "support/profiles.hpp"
#include "talus/kinematics/device_profile_json.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/plan_json.hpp"
#include "talus/sessions/sample_writer.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::testing {

StoreWithRun store_with_run(const sessions::StoreLocation& location, const std::string& patient_code) {
    sessions::SessionStore store(location);
    sessions::NewPatient new_patient;
    new_patient.code = patient_code;
    const sessions::Patient patient = store.add_patient(new_patient);
    sessions::NewRun run;
    run.patient_id = patient.id;
    run.plan_json =
        sessions::plan_to_json(single_exercise_plan(sessions::Movement::kDorsiflexion, -10, 15, 10, 50));
    run.profile_json = kinematics::device_profile_to_json(well_conditioned_profile());
    run.device = "sim";
    const sessions::RunRecord record = store.begin_run(run);
    return {std::move(store), patient, record};
}

std::vector<sessions::LoggedSample> logged_samples(std::size_t count, bool with_measured_angles) {
    const auto plan = single_exercise_plan(sessions::Movement::kDorsiflexion, -10, 15, 10, 50);
    const auto trajectory = sessions::expand_plan(
        plan, kinematics::make_mechanism(well_conditioned_profile()), kinematics::FootSide::kRight);
    std::vector<sessions::LoggedSample> samples;
    for (std::size_t i = 0; i < count; ++i) {
        sessions::LoggedSample sample;
        sample.sequence = static_cast<std::int64_t>(i);
        sample.commanded = trajectory.samples[i % trajectory.samples.size()];
        if (i % 2 == 1) {
            sample.measured_lengths_m = sample.commanded.lengths_m + Eigen::Vector3d::Constant(1e-4);
            if (with_measured_angles) {
                sample.measured_angles_rad = sample.commanded.angles_rad + Eigen::Vector3d::Constant(1e-3);
            }
            sample.device = sessions::DeviceReport{sample.commanded.t_s + 0.002, "moving", 0};
        }
        samples.push_back(sample);
    }
    return samples;
}

std::int64_t database_with_finished_run(const sessions::StoreLocation& location,
                                        const std::string& patient_code, std::size_t sample_count) {
    StoreWithRun fixture = store_with_run(location, patient_code);
    std::vector<sessions::LoggedSample> samples = logged_samples(sample_count);
    for (sessions::LoggedSample& sample : samples) {
        sample.measured_angles_rad.reset();
        if (sample.measured_lengths_m) {
            sample.measured_lengths_m = sample.commanded.lengths_m;
        }
    }
    fixture.store.append(fixture.run.id, samples);
    fixture.store.add_event(fixture.run.id, {1.0, sessions::EventKind::kNote, "fine"});
    fixture.store.finish_run(fixture.run.id, sessions::RunOutcome::kCompleted);
    return fixture.run.id;
}

namespace {

/// 64 hex digits of `text`'s std::hash, four times over with different salts.
std::string hex_of(const std::string& text) {
    std::string hex;
    for (char salt = 'a'; salt < 'e'; ++salt) {
        char part[17];
        std::snprintf(part, sizeof part, "%016zx", std::hash<std::string>{}(salt + text));
        hex += part;
    }
    return hex;
}

}  // namespace

sessions::AuditSeal test_audit_seal() {
    return sessions::AuditSeal(
        [](const sessions::AuditEntry& entry) {
            return hex_of(std::to_string(entry.id) + "\n" + entry.action + "\n" + entry.detail + "\n" +
                          entry.previous_hash);
        },
        [](const sessions::UserAccount& user) {
            return hex_of(std::to_string(user.id) + "\n" + user.name + "\n" +
                          std::string(sessions::role_name(user.role)) + "\n" + user.password_hash + "\n" +
                          user.disabled_at.value_or("-"));
        });
}

void execute_sql(const std::filesystem::path& file, const std::string& sql) {
    sqlite3* db = nullptr;
    if (sqlite3_open(file.c_str(), &db) != SQLITE_OK) {
        sqlite3_close(db);
        throw std::runtime_error("cannot open " + file.string());
    }
    char* message = nullptr;
    const int status = sqlite3_exec(db, sql.c_str(), nullptr, nullptr, &message);
    const std::string reason = message != nullptr ? message : "";
    sqlite3_free(message);
    sqlite3_close(db);
    if (status != SQLITE_OK) {
        throw std::runtime_error(file.string() + ": " + reason + " in: " + sql);
    }
}

std::string file_bytes(const std::filesystem::path& file) {
    std::ifstream stream(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
}

std::int64_t corrupt_a_page_of(const std::filesystem::path& file, const std::string& table) {
    std::vector<std::int64_t> leaves;
    std::int64_t page_size = 0;
    {
        sqlite3* db = nullptr;
        sqlite3_open(file.c_str(), &db);
        sqlite3_stmt* statement = nullptr;
        sqlite3_prepare_v2(db,
                           "SELECT pageno FROM dbstat WHERE name = ?1 AND pagetype = 'leaf' ORDER BY pageno",
                           -1, &statement, nullptr);
        sqlite3_bind_text(statement, 1, table.c_str(), -1, SQLITE_TRANSIENT);
        while (sqlite3_step(statement) == SQLITE_ROW) {
            leaves.push_back(sqlite3_column_int64(statement, 0));
        }
        sqlite3_finalize(statement);
        sqlite3_prepare_v2(db, "PRAGMA page_size", -1, &statement, nullptr);
        sqlite3_step(statement);
        page_size = sqlite3_column_int64(statement, 0);
        sqlite3_finalize(statement);
        sqlite3_close(db);
    }
    if (leaves.size() < 3) {
        throw std::runtime_error(table + " has too few pages to damage one in the middle");
    }
    const std::int64_t page = leaves[leaves.size() / 2];
    std::mt19937 random(20261214);
    std::string garbage(static_cast<std::size_t>(page_size), '\0');
    for (char& byte : garbage) {
        byte = static_cast<char>(random() & 0xff);
    }
    garbage[0] = '\xff';  // no b-tree page starts so
    std::fstream stream(file, std::ios::in | std::ios::out | std::ios::binary);
    stream.seekp((page - 1) * page_size);
    stream.write(garbage.data(), static_cast<std::streamsize>(garbage.size()));
    return page;
}

std::int64_t page_count(const std::filesystem::path& file) {
    sqlite3* db = nullptr;
    sqlite3_open(file.c_str(), &db);
    sqlite3_stmt* statement = nullptr;
    sqlite3_prepare_v2(db, "PRAGMA page_count", -1, &statement, nullptr);
    sqlite3_step(statement);
    const std::int64_t pages = sqlite3_column_int64(statement, 0);
    sqlite3_finalize(statement);
    sqlite3_close(db);
    return pages;
}

namespace {

/// Steps `sql` (with ?1 bound to `run_id`) until the file is full; throws on any other error.
void insert_until_full(sqlite3* db, const std::string& sql, std::int64_t run_id) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(db, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
        throw std::runtime_error(std::string("cannot prepare the filler: ") + sqlite3_errmsg(db));
    }
    for (int rows = 0;; ++rows) {
        sqlite3_bind_int64(statement, 1, run_id);
        sqlite3_bind_int64(statement, 2, rows);
        const int status = sqlite3_step(statement);
        sqlite3_reset(statement);
        if (status == SQLITE_FULL) {
            break;
        }
        if (status != SQLITE_DONE || rows > 1000000) {
            const std::string reason = sqlite3_errmsg(db);
            sqlite3_finalize(statement);
            throw std::runtime_error("the filler stopped before the file was full: " + reason);
        }
    }
    sqlite3_finalize(statement);
}

}  // namespace

FilledDatabase fill_to_the_last_page(const std::filesystem::path& file) {
    execute_sql(file,
                "CREATE TEMP TABLE filler_run AS SELECT * FROM runs WHERE id = (SELECT max(id) FROM runs);"
                "UPDATE filler_run SET id = (SELECT max(id) + 1 FROM runs);"
                "INSERT INTO runs SELECT * FROM filler_run;");
    sqlite3* db = nullptr;
    sqlite3_open(file.c_str(), &db);
    const FilledDatabase filled = [&] {
        sqlite3_exec(db, "PRAGMA synchronous = OFF", nullptr, nullptr, nullptr);
        sqlite3_stmt* statement = nullptr;
        sqlite3_prepare_v2(db, "SELECT max(id) FROM runs", -1, &statement, nullptr);
        sqlite3_step(statement);
        const std::int64_t filler_run = sqlite3_column_int64(statement, 0);
        sqlite3_finalize(statement);
        sqlite3_exec(db, "PRAGMA max_page_count = 1", nullptr, nullptr, nullptr);  // clamps to the size now
        // Zeros are stored in a byte each: no row the program logs is smaller than these.
        insert_until_full(db,
                          "INSERT INTO samples (run_id, sequence, t_s, exercise, repetition, phase, psi_rad, "
                          "theta_rad, phi_rad, psi_rate_rad_s, theta_rate_rad_s, phi_rate_rad_s, l1_m, l2_m, "
                          "l3_m, v1_m_s, v2_m_s, v3_m_s) VALUES (?1, ?2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, "
                          "0, 0, 0, 0)",
                          filler_run);
        insert_until_full(db, "INSERT INTO events (run_id, t_s, kind) VALUES (?1, ?2 * 0, '')", filler_run);
        return FilledDatabase{page_count(file), filler_run};
    }();
    sqlite3_close(db);
    return filled;
}

void remove_filler(const std::filesystem::path& file, const FilledDatabase& filled) {
    const std::string run = std::to_string(filled.filler_run_id);
    execute_sql(file, "DELETE FROM samples WHERE run_id = " + run + "; DELETE FROM events WHERE run_id = " +
                          run + "; DELETE FROM runs WHERE id = " + run + ";");
}

std::vector<std::filesystem::path> recovery_files_named_in(const std::string& message) {
    const std::string suffix = ".recovery.jsonl";
    std::vector<std::filesystem::path> files;
    for (std::size_t end = message.find(suffix); end != std::string::npos;
         end = message.find(suffix, end + suffix.size())) {
        const std::size_t start = message.rfind(' ', end);
        const std::size_t from = start == std::string::npos ? 0 : start + 1;
        const std::filesystem::path file = message.substr(from, end + suffix.size() - from);
        if (std::find(files.begin(), files.end(), file) == files.end()) {
            files.push_back(file);
        }
    }
    return files;
}

std::filesystem::path recovery_file_of_a_full_database(const std::filesystem::path& database,
                                                       std::int64_t run_id, std::size_t sample_count) {
    sessions::SampleWriterOptions options;
    options.flush_interval = std::chrono::milliseconds(10);
    const FilledDatabase filled = fill_to_the_last_page(database);
    options.max_page_count = filled.page_count;
    sessions::SampleWriter writer(database, run_id, options);
    for (const sessions::LoggedSample& sample : logged_samples(sample_count)) {
        writer.push(sample);
    }
    writer.close();
    remove_filler(database, filled);
    if (writer.recovery().files.size() != 1) {
        throw std::runtime_error("the full database's run left " +
                                 std::to_string(writer.recovery().files.size()) + " recovery files, not one");
    }
    return writer.recovery().files[0];
}

std::int64_t samples_in_recovery_file(const std::filesystem::path& file) {
    std::ifstream stream(file);
    std::int64_t samples = 0;
    for (std::string line; std::getline(stream, line);) {
        samples += line.rfind("{\"sample\":", 0) == 0 ? 1 : 0;
    }
    return samples;
}

void database_at_version(const std::filesystem::path& file, int version) {
    std::string sql;
    for (int i = 0; i < version; ++i) {
        sql += std::string(sessions::detail::kMigrations[static_cast<std::size_t>(i)].sql) + ";";
    }
    execute_sql(file, sql + "PRAGMA user_version = " + std::to_string(version) + ";");
}

}  // namespace talus::testing
