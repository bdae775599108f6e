#include "talus/sessions/sample_writer.hpp"

#include <span>
#include <string_view>

#include "run_recovery_file.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::sessions {
namespace {

template <typename T>
void append_all(std::vector<T>& into, std::vector<T>& from) {
    into.insert(into.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
    from.clear();
}

/// The recovery lines of the items of each kind past the first `from` of them.
template <typename Samples, typename Measurements, typename Events>
std::string lines_after(const Samples& samples, const Measurements& measurements, const Events& events,
                        const std::array<std::size_t, 3>& from) {
    auto tail = [](const auto& items, std::size_t first) { return std::span(items).subspan(first); };
    return detail::recovery_lines(tail(samples, from[0]), tail(measurements, from[1]), tail(events, from[2]));
}

/// SQLite's "UNIQUE constraint failed: ..." or PostgreSQL's "... violates unique constraint ...".
bool is_constraint_failure(const std::exception& error) {
    const std::string_view what = error.what();
    return what.find("constraint failed") != std::string_view::npos ||
           what.find("violates") != std::string_view::npos;
}

}  // namespace

SampleWriter::SampleWriter(const StoreLocation& database, std::int64_t run_id, SampleWriterOptions options)
    : location_(database),
      run_id_(run_id),
      options_(options),
      // The run's recorder opened (and checked) the file a moment ago.
      store_(std::make_unique<SessionStore>(database, OpenCheck::kNone, options.deadlines)) {
    store_->set_wait_hook([this] { spool_while_waiting(); });
    if (options_.max_page_count > 0) {
        store_->set_max_page_count(options_.max_page_count);
    }
    if (!store_->run(run_id)) {
        throw StoreError(database.display() + ": no run with id " + std::to_string(run_id) +
                         " to log samples into");
    }
    thread_ = std::thread([this] { run(); });
}

SampleWriter::~SampleWriter() {
    close();
}

void SampleWriter::push(const LoggedSample& sample) {
    std::lock_guard lock(mutex_);
    if (!closed_) {
        queue_.samples.push_back(sample);
    }
}

void SampleWriter::push(const Measurement& measurement) {
    std::lock_guard lock(mutex_);
    if (!closed_) {
        queue_.measurements.push_back(measurement);
    }
}

void SampleWriter::push(const RunEvent& event) {
    std::lock_guard lock(mutex_);
    if (!closed_) {
        queue_.events.push_back(event);
    }
}

bool SampleWriter::flush() {
    std::unique_lock lock(mutex_);
    if (!thread_.joinable() || stopping_) {
        return last_flush_ok_ && queue_.empty();
    }
    const std::uint64_t request = ++flush_requests_;
    wake_.notify_one();
    flushed_.wait(lock, [&] { return flushes_done_ >= request; });
    return last_flush_ok_;
}

void SampleWriter::close() {
    {
        std::lock_guard lock(mutex_);
        if (closed_) {
            return;
        }
        closed_ = true;
        stopping_ = true;
    }
    wake_.notify_one();
    if (thread_.joinable()) {
        thread_.join();
    }
}

std::optional<std::string> SampleWriter::error() const {
    std::lock_guard lock(mutex_);
    return error_;
}

std::int64_t SampleWriter::samples_committed() const {
    std::lock_guard lock(mutex_);
    return samples_committed_;
}

std::int64_t SampleWriter::rows_waiting() const {
    std::lock_guard lock(mutex_);
    return rows_kept_ + static_cast<std::int64_t>(queue_.rows());
}

RecoveryReport SampleWriter::recovery() const {
    std::lock_guard lock(mutex_);
    return recovery_;
}

SampleWriter::CommitResult SampleWriter::commit(Queue& batch) {
    CommitResult result;
    try {
        committing_ = &batch;  // the wait hook may copy it to the recovery file meanwhile, never change it
        commit_started_ = std::chrono::steady_clock::now();
        store_->append(run_id_, batch.samples, batch.measurements, batch.events);
        committing_ = nullptr;
        result.samples_committed = static_cast<std::int64_t>(batch.samples.size());
        batch = Queue{};
        return result;
    } catch (const std::exception& error) {
        committing_ = nullptr;
        result.ok = false;
        result.error = error.what();
        if (!is_constraint_failure(error)) {
            return result;  // disk full, file gone, locked: the whole batch waits for the next try
        }
    }
    // A row the database refuses for good (a sequence logged twice) must not hold back the rows around it:
    // commit one by one, drop only what is refused, and say so.
    Queue kept;
    std::string refused;
    std::string other_failure;
    auto one_by_one = [&](auto& items, auto&& append_one, auto& kept_items) {
        for (auto& item : items) {
            try {
                append_one(item);
            } catch (const std::exception& error) {
                if (is_constraint_failure(error)) {
                    refused = error.what();
                } else {
                    other_failure = error.what();
                    kept_items.push_back(std::move(item));
                }
            }
        }
    };
    one_by_one(
        batch.samples,
        [&](const LoggedSample& sample) {
            store_->append(run_id_, std::span(&sample, 1));
            ++result.samples_committed;
        },
        kept.samples);
    one_by_one(
        batch.measurements, [&](const Measurement& m) { store_->append(run_id_, {}, std::span(&m, 1)); },
        kept.measurements);
    one_by_one(
        batch.events, [&](const RunEvent& event) { store_->append(run_id_, {}, {}, std::span(&event, 1)); },
        kept.events);
    // What failed for another reason than a refusal is what the caller must keep; say that first.
    result.error = other_failure.empty()
                       ? "refused by the database and dropped: " + refused
                       : other_failure + " (and refused by the database and dropped: " + refused + ")";
    batch = std::move(kept);
    return result;
}

std::string SampleWriter::keep_message(const std::string& failure) {
    if (first_failure_.empty()) {
        first_failure_ = failure;
    }
    ensure_recovery_file();
    const std::string where = recovery_file_ ? "saved to " + recovery_file_->path().string()
                                             : "lost, because no recovery file could be made either (" +
                                                   recovery_unavailable_ + ")";
    return failure + "; the run log is kept in memory and retried, and " + where +
           " if the database stays unwritable";
}

bool SampleWriter::ensure_recovery_file() {
    if (!recovery_file_ && recovery_unavailable_.empty()) {
        std::string why_not;
        if (auto created = detail::RecoveryFile::create(location_, run_id_, 0, why_not)) {
            recovery_file_ = std::make_unique<detail::RecoveryFile>(std::move(*created));
        } else {
            recovery_unavailable_ = why_not;
        }
    }
    return recovery_file_ != nullptr;
}

void SampleWriter::save_to_recovery(Queue& batch) {
    saving_to_recovery_ = true;
    const std::string lines = detail::recovery_lines(batch.samples, batch.measurements, batch.events);
    std::size_t next_place = 0;
    bool saved = false;
    while (!saved) {
        if (!recovery_file_) {
            std::string why_not;
            auto created = detail::RecoveryFile::create(location_, run_id_, next_place, why_not);
            if (!created) {
                recovery_unavailable_ = why_not;
                break;
            }
            recovery_file_ = std::make_unique<detail::RecoveryFile>(std::move(*created));
        }
        saved = recovery_file_->append(lines);
        if (!saved) {
            // That place is full too: what it holds stays there, the rest goes to the next place.
            next_place = recovery_file_->place() + 1;
            if (!recovery_file_holds_rows_) {
                recovery_file_->remove();
            }
            recovery_file_.reset();
            recovery_file_holds_rows_ = false;
        }
    }
    std::lock_guard lock(mutex_);
    if (saved) {
        if (!recovery_file_holds_rows_) {
            recovery_.files.push_back(recovery_file_->path());
            recovery_file_holds_rows_ = true;
        }
        recovery_.samples += static_cast<std::int64_t>(batch.samples.size());
        recovery_.measurements += static_cast<std::int64_t>(batch.measurements.size());
        recovery_.events += static_cast<std::int64_t>(batch.events.size());
        error_ = first_failure_ + "; the run log from then on is saved to " + recovery_file_->path().string();
    } else {
        recovery_.rows_lost += static_cast<std::int64_t>(batch.rows());
        error_ = first_failure_ + "; " + std::to_string(recovery_.rows_lost) +
                 " rows of the run log could not be saved anywhere (" + recovery_unavailable_ + ")";
    }
    batch = Queue{};
}

void SampleWriter::mirror(const Queue& batch, bool intact) {
    if (!recovery_file_ || mirror_refused_ || saving_to_recovery_) {
        return;
    }
    if (!intact) {
        unmirror();
    }
    const std::string lines = lines_after(batch.samples, batch.measurements, batch.events, mirrored_);
    if (lines.empty()) {
        return;
    }
    if (!recovery_file_->append(lines)) {
        mirror_refused_ = true;  // that disk is full too: the rows wait in memory only, as before
        unmirror();
        return;
    }
    mirrored_ = {batch.samples.size(), batch.measurements.size(), batch.events.size()};
}

void SampleWriter::unmirror() {
    constexpr std::array<std::size_t, 3> none{0, 0, 0};
    if ((mirrored_ != none || arrivals_mirrored_ != none) && recovery_file_ &&
        !recovery_file_->cut_to_header()) {
        // Rows the database now holds must not stay in a file that would be imported: without them, or gone.
        recovery_file_->remove();
        recovery_file_.reset();
    }
    mirrored_ = none;
    arrivals_mirrored_ = none;
}

void SampleWriter::spool_while_waiting() {
    if (committing_ == nullptr || saving_to_recovery_ || mirror_refused_) {
        return;
    }
    const auto now = std::chrono::steady_clock::now();
    if (now - commit_started_ < options_.spool_after || now - last_spool_ < options_.flush_interval) {
        return;  // not late yet, or copied a moment ago (each copy is fsynced)
    }
    last_spool_ = now;
    if (!ensure_recovery_file()) {
        return;
    }
    const Queue& batch = *committing_;
    mirror(batch, true);
    if (!recovery_file_ || mirror_refused_) {
        return;
    }
    {
        std::lock_guard lock(mutex_);
        append_all(arrivals_.samples, queue_.samples);
        append_all(arrivals_.measurements, queue_.measurements);
        append_all(arrivals_.events, queue_.events);
        rows_kept_ = static_cast<std::int64_t>(batch.rows() + arrivals_.rows());
    }
    const std::string lines =
        lines_after(arrivals_.samples, arrivals_.measurements, arrivals_.events, arrivals_mirrored_);
    if (lines.empty()) {
        return;
    }
    if (!recovery_file_->append(lines)) {
        mirror_refused_ = true;
        unmirror();
        return;
    }
    arrivals_mirrored_ = {arrivals_.samples.size(), arrivals_.measurements.size(), arrivals_.events.size()};
}

bool SampleWriter::take_arrivals(Queue& batch, bool intact) {
    if (arrivals_.empty()) {
        return intact;
    }
    if (batch.empty()) {
        // The batch is in the database, the file must hold the arrivals alone; they have waited long.
        unmirror();
        batch = std::move(arrivals_);
        arrivals_ = Queue{};
        mirror(batch, true);
        return true;
    }
    // The file holds the batch, then the arrivals' first rows of each kind: still the waiting rows' first
    // rows of each kind once they join, if the batch is there whole.
    constexpr std::array<std::size_t, 3> none{0, 0, 0};
    const std::array<std::size_t, 3> batch_rows{batch.samples.size(), batch.measurements.size(),
                                                batch.events.size()};
    const bool still_first_rows = intact && (arrivals_mirrored_ == none || mirrored_ == batch_rows);
    if (still_first_rows) {
        for (std::size_t kind = 0; kind < 3; ++kind) {
            mirrored_[kind] += arrivals_mirrored_[kind];
        }
    }
    arrivals_mirrored_ = none;
    append_all(batch.samples, arrivals_.samples);
    append_all(batch.measurements, arrivals_.measurements);
    append_all(batch.events, arrivals_.events);
    return still_first_rows;
}

void SampleWriter::run() {
    Queue batch;  // what the database has not taken yet, oldest first
    for (;;) {
        std::uint64_t requests_seen = 0;
        bool stopping = false;
        {
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, options_.flush_interval,
                           [&] { return stopping_ || flush_requests_ > flushes_done_; });
            requests_seen = flush_requests_;
            stopping = stopping_;
            append_all(batch.samples, queue_.samples);
            append_all(batch.measurements, queue_.measurements);
            append_all(batch.events, queue_.events);
            rows_kept_ = static_cast<std::int64_t>(batch.rows());  // waiting still, while it is committed
        }
        CommitResult result;
        std::optional<std::string> message;
        if (!batch.empty()) {
            if (saving_to_recovery_) {
                save_to_recovery(batch);
                result.ok = false;
            } else {
                const std::size_t rows_before = batch.rows();
                result = commit(batch);
                const bool intact = take_arrivals(batch, batch.rows() == rows_before);
                message = result.error;
                if (batch.empty()) {
                    unmirror();  // every waiting row is in the database
                } else if (!result.ok) {
                    message = keep_message(*result.error);
                    if (batch.rows() > options_.max_kept_rows) {
                        unmirror();  // written whole, once, below
                        save_to_recovery(batch);
                        message.reset();  // save_to_recovery said where
                    } else {
                        mirror(batch, intact);
                    }
                }
            }
        }
        {
            std::lock_guard lock(mutex_);
            samples_committed_ += result.samples_committed;
            rows_kept_ = static_cast<std::int64_t>(batch.rows());
            if (message) {
                error_ = message;
            } else if (result.ok && result.samples_committed > 0 && !saving_to_recovery_) {
                error_.reset();
            }
            last_flush_ok_ = result.ok;
            flushes_done_ = requests_seen;
        }
        flushed_.notify_all();
        if (stopping) {
            finish(batch);
            return;
        }
    }
}

void SampleWriter::finish(Queue& batch) {
    // One more try for what the database refused; what it still refuses goes to the recovery file.
    if (!batch.empty() && !saving_to_recovery_) {
        const CommitResult result = commit(batch);
        take_arrivals(batch, false);
        std::lock_guard lock(mutex_);
        samples_committed_ += result.samples_committed;
        if (result.ok) {
            error_.reset();
            last_flush_ok_ = true;
        } else if (batch.empty()) {
            error_ = result.error;  // only refusals: dropped, and said so
        }
    }
    unmirror();  // what is left is written whole below; what the last try committed is in the database
    if (!batch.empty()) {
        save_to_recovery(batch);
    }
    if (recovery_file_ && !recovery_file_holds_rows_) {
        recovery_file_->remove();  // made at a failure the database recovered from: nothing in it
    }
    recovery_file_.reset();  // nothing more goes to it: its lock is released, and it may be imported
}

}  // namespace talus::sessions
