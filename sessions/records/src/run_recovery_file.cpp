#include "run_recovery_file.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <mutex>
#include <utility>

#include <nlohmann/json.hpp>

#include "event_args_json.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions::detail {
namespace {

using nlohmann::json;

json vector_json(const Eigen::Vector3d& vector) {
    return json::array({vector[0], vector[1], vector[2]});
}

json device_json(const DeviceReport& report) {
    return {{"time_s", report.device_time_s}, {"state", report.state}, {"fault_bits", report.fault_bits}};
}

json sample_json(const LoggedSample& sample) {
    const TrajectorySample& c = sample.commanded;
    json out{{"sequence", sample.sequence},
             {"t_s", c.t_s},
             {"exercise", c.exercise_index},
             {"repetition", c.repetition},
             {"phase", static_cast<int>(c.phase)},
             {"angles_rad", vector_json(c.angles_rad)},
             {"angular_velocity_rad_s", vector_json(c.angular_velocity_rad_s)},
             {"lengths_m", vector_json(c.lengths_m)},
             {"leg_speeds_m_s", vector_json(c.leg_speeds_m_s)}};
    if (sample.measured_lengths_m) {
        out["measured_lengths_m"] = vector_json(*sample.measured_lengths_m);
    }
    if (sample.measured_angles_rad) {
        out["measured_angles_rad"] = vector_json(*sample.measured_angles_rad);
    }
    if (sample.device) {
        out["device"] = device_json(*sample.device);
    }
    return out;
}

json measurement_json(const Measurement& measurement) {
    json out{{"sequence", measurement.sequence}, {"lengths_m", vector_json(measurement.lengths_m)}};
    if (measurement.angles_rad) {
        out["angles_rad"] = vector_json(*measurement.angles_rad);
    }
    if (measurement.device) {
        out["device"] = device_json(*measurement.device);
    }
    return out;
}

/// One line; what a device said that is not UTF-8 is written with U+FFFD rather than lost.
std::string line(const json& value) {
    return value.dump(-1, ' ', false, json::error_handler_t::replace) + "\n";
}

std::string file_stamp() {
    const std::time_t now = std::time(nullptr);
    std::tm utc{};
    gmtime_r(&now, &utc);
    char text[32];
    std::strftime(text, sizeof text, "%Y%m%dT%H%M%SZ", &utc);
    return text;
}

bool write_all(int fd, const std::string& text) {
    std::size_t written = 0;
    while (written < text.size()) {
        const ssize_t now = ::write(fd, text.data() + written, text.size() - written);
        if (now < 0 && errno == EINTR) {
            continue;
        }
        if (now <= 0) {
            return false;
        }
        written += static_cast<std::size_t>(now);
    }
    return ::fsync(fd) == 0;
}

}  // namespace

std::vector<std::filesystem::path> recovery_directories(const StoreLocation& database) {
    std::vector<std::filesystem::path> places;
    auto add = [&](const std::filesystem::path& place) {
        if (place.empty()) {
            return;
        }
        std::error_code ignored;
        const std::filesystem::path absolute = std::filesystem::absolute(place, ignored).lexically_normal();
        for (const std::filesystem::path& known : places) {
            if (known == absolute) {
                return;
            }
        }
        places.push_back(absolute);
    };
    if (database.is_file()) {
        const std::filesystem::path& file = database.file();
        add(file.has_parent_path() ? file.parent_path() : std::filesystem::path("."));
    }
    for (const char* variable : {"XDG_RUNTIME_DIR", "TMPDIR"}) {
        if (const char* value = std::getenv(variable); value != nullptr && *value != '\0') {
            add(value);
        }
    }
    add("/tmp");
    return places;
}

std::string recovery_database_name(const StoreLocation& database) {
    if (!database.is_file()) {
        return database.display();
    }
    // Resolved, so that the same file reached through a link (or "./") is the same database.
    std::error_code error;
    const std::filesystem::path resolved = std::filesystem::weakly_canonical(database.file(), error);
    return error ? std::filesystem::absolute(database.file(), error).lexically_normal().string()
                 : resolved.string();
}

namespace {

struct NotedIds {
    std::mutex mutex;
    std::map<std::string, std::string> by_database;
};

NotedIds& noted_ids() {
    static NotedIds ids;
    return ids;
}

}  // namespace

void note_database_id(const StoreLocation& database, const std::string& id) {
    NotedIds& ids = noted_ids();
    const std::lock_guard lock(ids.mutex);
    ids.by_database[recovery_database_name(database)] = id;
}

std::string noted_database_id(const StoreLocation& database) {
    NotedIds& ids = noted_ids();
    const std::lock_guard lock(ids.mutex);
    const auto found = ids.by_database.find(recovery_database_name(database));
    return found == ids.by_database.end() ? std::string() : found->second;
}

std::string recovery_file_stem(const StoreLocation& database) {
    return database.is_file() ? database.file().filename().string() : std::string("clinic-server");
}

std::string recovery_header_line(const RunRecoveryHeader& header) {
    json out{{"format", kRecoveryFormat},
             {"version", 1},
             {"database", header.database},
             {"run_id", header.run_id},
             {"created_at", header.created_at},
             {"note",
              "what the database could not take; the console offers to import it (Settings), or: "
              "talus-cli db recover THIS-FILE --db DATABASE"}};
    if (!header.database_id.empty()) {
        out["database_id"] = header.database_id;
    }
    return line(out);
}

std::optional<RecoveryFile> RecoveryFile::create(const StoreLocation& database, std::int64_t run_id,
                                                 std::size_t skip, std::string& why_not) {
    const std::vector<std::filesystem::path> places = recovery_directories(database);
    const std::string name = recovery_file_stem(database) + ".run-" + std::to_string(run_id) + "-" +
                             file_stamp() + std::string(kRecoveryFileSuffix);
    const std::string header = recovery_header_line(
        {run_id, recovery_database_name(database), utc_now_iso8601(), noted_database_id(database)});
    why_not.clear();
    for (std::size_t place = skip; place < places.size(); ++place) {
        const std::filesystem::path path = places[place] / name;
        const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC | O_NOFOLLOW, 0600);
        if (fd < 0) {
            why_not += (why_not.empty() ? "" : "; ") + path.string() + ": " + std::strerror(errno);
            continue;
        }
        ::fchmod(fd, 0600);
        ::flock(fd, LOCK_EX | LOCK_NB);  // new (O_EXCL): nobody else holds it
        const bool written = write_all(fd, header);
        const int error = errno;
        if (written) {
            return RecoveryFile(path, place, fd, header.size());
        }
        ::close(fd);
        ::unlink(path.c_str());
        why_not += (why_not.empty() ? "" : "; ") + path.string() + ": " + std::strerror(error);
    }
    return std::nullopt;
}

RecoveryFile::RecoveryFile(RecoveryFile&& other) noexcept
    : path_(std::move(other.path_)),
      place_(other.place_),
      lock_fd_(std::exchange(other.lock_fd_, -1)),
      header_bytes_(other.header_bytes_) {}

RecoveryFile& RecoveryFile::operator=(RecoveryFile&& other) noexcept {
    if (this != &other) {
        if (lock_fd_ >= 0) {
            ::close(lock_fd_);
        }
        path_ = std::move(other.path_);
        place_ = other.place_;
        lock_fd_ = std::exchange(other.lock_fd_, -1);
        header_bytes_ = other.header_bytes_;
    }
    return *this;
}

RecoveryFile::~RecoveryFile() {
    if (lock_fd_ >= 0) {
        ::close(lock_fd_);  // and with it the lock
    }
}

bool recovery_file_in_use(const std::filesystem::path& file) {
    const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        return false;
    }
    const bool held = ::flock(fd, LOCK_SH | LOCK_NB) != 0 && errno == EWOULDBLOCK;
    ::close(fd);
    return held;
}

bool RecoveryFile::append(const std::string& lines) {
    return append_to_recovery_file(path_, lines);
}

bool append_to_recovery_file(const std::filesystem::path& file, const std::string& lines) {
    const int fd = ::open(file.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        return false;
    }
    struct stat before {};
    ::fstat(fd, &before);
    const bool written = write_all(fd, lines);
    if (!written) {
        // A line cut short would make the file unreadable past it: take back what this write added.
        [[maybe_unused]] const int cut = ::ftruncate(fd, before.st_size);
    }
    ::close(fd);
    return written;
}

void RecoveryFile::remove() const {
    ::unlink(path_.c_str());
}

bool RecoveryFile::cut_to_header() const {
    const int fd = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) {
        return false;
    }
    const bool cut = ::ftruncate(fd, static_cast<off_t>(header_bytes_)) == 0 && ::fsync(fd) == 0;
    ::close(fd);
    return cut;
}

std::string recovery_lines(std::span<const LoggedSample> samples, std::span<const Measurement> measurements,
                           std::span<const RunEvent> events) {
    std::string out;
    for (const LoggedSample& sample : samples) {
        out += line({{"sample", sample_json(sample)}});
    }
    for (const Measurement& measurement : measurements) {
        out += line({{"measurement", measurement_json(measurement)}});
    }
    for (const RunEvent& event : events) {
        out += line({{"event",
                      {{"t_s", event.t_s},
                       {"kind", std::string(event_kind_name(event.kind))},
                       {"message", event.message},
                       {"code", event.code},
                       {"args", detail::event_args_to_json(event.args)}}}});
    }
    return out;
}

std::string recovery_outcome_line(RunOutcome outcome, const std::string& ended_at) {
    return line({{"outcome", std::string(outcome_name(outcome))}, {"ended_at", ended_at}});
}

}  // namespace talus::sessions::detail
