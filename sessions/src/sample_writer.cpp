#include "talus/sessions/sample_writer.hpp"

#include "talus/sessions/session_store.hpp"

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

bool SampleWriter::commit(Queue& batch) {
    try {
        store_->append(run_id_, batch.samples, batch.measurements, batch.events);
        return true;
    } catch (const std::exception& error) {
        std::lock_guard lock(mutex_);
        error_ = error.what();
        return false;
    }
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
