#include "talus/sessions/sample_writer.hpp"

#include "talus/sessions/session_store.hpp"

#include <string_view>

namespace talus::sessions {
namespace {

template <typename T>
void append_all(std::vector<T>& into, std::vector<T>& from) {
    into.insert(into.end(), std::make_move_iterator(from.begin()), std::make_move_iterator(from.end()));
    from.clear();
}

}  // namespace

SampleWriter::SampleWriter(const std::filesystem::path& database, std::int64_t run_id,
                           SampleWriterOptions options)
    : run_id_(run_id), options_(options), store_(std::make_unique<SessionStore>(database)) {
    if (!store_->run(run_id)) {
        throw StoreError(database.string() + ": no run with id " + std::to_string(run_id) +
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

namespace {

bool is_constraint_failure(const std::exception& error) {
    return std::string_view(error.what()).find("constraint failed") != std::string_view::npos;
}

}  // namespace

bool SampleWriter::commit(Queue& batch) {
    try {
        store_->append(run_id_, batch.samples, batch.measurements, batch.events);
        return true;
    } catch (const std::exception& error) {
        {
            std::lock_guard lock(mutex_);
            error_ = error.what();
        }
        if (!is_constraint_failure(error)) {
            return false;  // disk full, file gone, locked: the whole batch waits for the next try
        }
    }
    // A row the database refuses for good (a sequence logged twice) must not hold back the rows around it:
    // commit one by one, drop only what is refused, and say so.
    Queue kept;
    std::string refused;
    auto one_by_one = [&](auto& items, auto&& append_one, auto& kept_items) {
        for (auto& item : items) {
            try {
                append_one(item);
            } catch (const std::exception& error) {
                if (is_constraint_failure(error)) {
                    refused = error.what();
                } else {
                    kept_items.push_back(std::move(item));
                }
            }
        }
    };
    std::int64_t committed = 0;
    one_by_one(
        batch.samples,
        [&](const LoggedSample& sample) {
            store_->append(run_id_, std::span(&sample, 1));
            ++committed;
        },
        kept.samples);
    one_by_one(
        batch.measurements, [&](const Measurement& m) { store_->append(run_id_, {}, std::span(&m, 1)); },
        kept.measurements);
    one_by_one(
        batch.events, [&](const RunEvent& event) { store_->append(run_id_, {}, {}, std::span(&event, 1)); },
        kept.events);
    std::lock_guard lock(mutex_);
    samples_committed_ += committed;
    error_ = "refused by the database and dropped: " + refused;
    // What was committed one by one is no longer part of the batch; what failed for another reason stays.
    batch = std::move(kept);
    return false;
}

void SampleWriter::run() {
    Queue batch;
    for (;;) {
        std::uint64_t requests_seen = 0;
        bool stopping = false;
        {
            std::unique_lock lock(mutex_);
            wake_.wait_for(lock, options_.flush_interval,
                           [&] { return stopping_ || flush_requests_ > flushes_done_; });
            requests_seen = flush_requests_;
            stopping = stopping_;
            // A batch that failed before goes first, so the rows stay in order.
            append_all(batch.samples, queue_.samples);
            append_all(batch.measurements, queue_.measurements);
            append_all(batch.events, queue_.events);
        }
        bool ok = true;
        std::int64_t committed = 0;
        if (!batch.empty()) {
            ok = commit(batch);
            if (ok) {
                committed = static_cast<std::int64_t>(batch.samples.size());
                batch = Queue{};
            }
        }
        {
            std::lock_guard lock(mutex_);
            samples_committed_ += committed;
            if (ok && committed > 0) {
                error_.reset();
            }
            last_flush_ok_ = ok;
            flushes_done_ = requests_seen;
        }
        flushed_.notify_all();
        if (stopping) {
            // On close: one more try for a batch that failed; what still fails is reported, not hidden.
            if (!ok && !batch.empty() && commit(batch)) {
                std::lock_guard lock(mutex_);
                samples_committed_ += static_cast<std::int64_t>(batch.samples.size());
                error_.reset();
                last_flush_ok_ = true;
            }
            return;
        }
    }
}

}  // namespace talus::sessions
