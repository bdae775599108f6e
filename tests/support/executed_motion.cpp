#include "support/executed_motion.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace talus::testing {

namespace {

/// The commanded lengths at run time t_s, linear between samples.
kinematics::LegLengths commanded_at(const std::vector<sessions::LoggedSample>& commanded, double t_s) {
    const auto after =
        std::upper_bound(commanded.begin(), commanded.end(), t_s,
                         [](double t, const sessions::LoggedSample& s) { return t < s.commanded.t_s; });
    if (after == commanded.begin()) {
        return commanded.front().commanded.lengths_m;
    }
    if (after == commanded.end()) {
        return commanded.back().commanded.lengths_m;
    }
    const auto& before = (after - 1)->commanded;
    const double fraction = (t_s - before.t_s) / (after->commanded.t_s - before.t_s);
    return before.lengths_m + fraction * (after->commanded.lengths_m - before.lengths_m);
}

/// The worst error of the ticks [first, last) taken every `stride`, at offset_s.
double worst_error(const std::vector<ExecutedTick>& ticks, std::size_t first, std::size_t last,
                   std::size_t stride, const std::vector<sessions::LoggedSample>& commanded,
                   double offset_s) {
    double worst_m = 0.0;
    for (std::size_t i = first; i < last; i += stride) {
        const kinematics::LegLengths expected_m = commanded_at(commanded, ticks[i].time_s - offset_s);
        worst_m = std::max(worst_m, (ticks[i].lengths_m - expected_m).cwiseAbs().maxCoeff());
    }
    return worst_m;
}

/// The offset in [from_s, to_s] at step_s with the least worst error.
double best_offset(const std::vector<ExecutedTick>& ticks, std::size_t first, std::size_t last,
                   std::size_t stride, const std::vector<sessions::LoggedSample>& commanded, double from_s,
                   double to_s, double step_s) {
    double best_s = from_s;
    double best_error_m = INFINITY;
    for (double offset_s = from_s; offset_s <= to_s; offset_s += step_s) {
        const double error_m = worst_error(ticks, first, last, stride, commanded, offset_s);
        if (error_m < best_error_m) {
            best_error_m = error_m;
            best_s = offset_s;
        }
    }
    return best_s;
}

}  // namespace

std::vector<ExecutedTick> read_execution_record(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) {
        throw std::runtime_error("no record file " + file.string());
    }
    std::string line;
    std::getline(in, line);
    if (line != "device_time_us,l1_um,l2_um,l3_um") {
        throw std::runtime_error("record file " + file.string() + " starts with '" + line + "'");
    }
    std::vector<ExecutedTick> ticks;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        long long time_us = 0, l1 = 0, l2 = 0, l3 = 0;
        char comma = 0;
        fields >> time_us >> comma >> l1 >> comma >> l2 >> comma >> l3;
        ticks.push_back({time_us * 1e-6, kinematics::LegLengths(l1 * 1e-6, l2 * 1e-6, l3 * 1e-6)});
    }
    return ticks;
}

std::vector<ExecutedTick> executed_ticks(const std::vector<device::ExecutedSample>& samples) {
    std::vector<ExecutedTick> ticks;
    ticks.reserve(samples.size());
    for (const auto& sample : samples) {
        ticks.push_back({sample.time_us * 1e-6,
                         kinematics::LegLengths(sample.lengths_um[0] * 1e-6, sample.lengths_um[1] * 1e-6,
                                                sample.lengths_um[2] * 1e-6)});
    }
    return ticks;
}

MotionMatch match_motion(const std::vector<ExecutedTick>& executed,
                         const std::vector<sessions::LoggedSample>& commanded) {
    MotionMatch match;
    if (executed.size() < 2 || commanded.size() < 2) {
        return match;
    }
    const double from_s = commanded.front().commanded.t_s;
    const double to_s = commanded.back().commanded.t_s;
    // Where the device's clock puts the run: the executed ticks whose time, less an offset in +-10 s, falls
    // within the run. A coarse search on every tenth tick, then a fine one on all of them.
    const auto ticks_within = [&](double offset_s) {
        const auto first =
            std::lower_bound(executed.begin(), executed.end(), from_s + offset_s,
                             [](const ExecutedTick& tick, double t) { return tick.time_s < t; });
        const auto last =
            std::upper_bound(executed.begin(), executed.end(), to_s + offset_s,
                             [](double t, const ExecutedTick& tick) { return t < tick.time_s; });
        return std::pair<std::size_t, std::size_t>(first - executed.begin(), last - executed.begin());
    };
    // The coarse offset: the run's span in device time, slid along the record.
    double coarse_s = 0.0;
    double coarse_error_m = INFINITY;
    for (double offset_s = executed.front().time_s - from_s; offset_s <= executed.back().time_s - to_s;
         offset_s += 0.002) {
        const auto [first, last] = ticks_within(offset_s);
        if (last <= first) {
            continue;
        }
        const double error_m = worst_error(executed, first, last, 20, commanded, offset_s);
        if (error_m < coarse_error_m) {
            coarse_error_m = error_m;
            coarse_s = offset_s;
        }
    }
    const auto [first, last] = ticks_within(coarse_s);
    match.offset_s =
        best_offset(executed, first, last, 1, commanded, coarse_s - 0.003, coarse_s + 0.003, 1e-5);
    match.max_error_m = worst_error(executed, first, last, 1, commanded, match.offset_s);
    for (std::size_t i = first; i < last; ++i) {
        const double t_s = executed[i].time_s - match.offset_s;
        if ((executed[i].lengths_m - commanded_at(commanded, t_s)).cwiseAbs().maxCoeff() >=
            match.max_error_m) {
            match.worst_at_s = t_s;
            break;
        }
    }
    match.ticks = last - first;
    for (std::size_t start = first, i = first + 1; i <= last; ++i) {
        if (i < last && (executed[i].lengths_m - executed[start].lengths_m).cwiseAbs().maxCoeff() <= 1e-6) {
            continue;
        }
        const double from_s = executed[start].time_s - match.offset_s;
        const double to_s = executed[i - 1].time_s - match.offset_s;
        const double planned_m =
            (commanded_at(commanded, to_s) - commanded_at(commanded, from_s)).cwiseAbs().maxCoeff();
        if (planned_m > 20e-6) {
            match.longest_standstill_s = std::max(match.longest_standstill_s, to_s - from_s);
        }
        start = i;
    }
    // The timing: each half second's own best offset, near the run's.
    for (std::size_t begin = first; begin < last;) {
        std::size_t end = begin;
        while (end < last && executed[end].time_s < executed[begin].time_s + 0.5) {
            ++end;
        }
        const double window_s = best_offset(executed, begin, end, 1, commanded, match.offset_s - 0.01,
                                            match.offset_s + 0.01, 5e-5);
        match.max_timing_error_s = std::max(match.max_timing_error_s, std::abs(window_s - match.offset_s));
        begin = end;
    }
    return match;
}

}  // namespace talus::testing
