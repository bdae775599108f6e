#pragma once
// Validation reports one violation per limit and per run of samples, so a pose that is beyond the pain-free
// range, the clinical range and a joint's limit at once is three violations over the same seconds. A
// clinician reads them as one stretch of the plan with three causes: this groups the violations whose times
// overlap, so that each stretch is shown once, with every cause.
#include <cstddef>
#include <vector>

#include "talus/sessions/violation.hpp"

namespace talus::clinic {

struct ViolationStretch {
    double start_s = 0.0;
    double end_s = 0.0;
    /// Indices into the report's violations, by start time (then in the report's order).
    std::vector<std::size_t> causes;
};

/// The stretches of a report, by start time; violations that overlap or touch (one ends where the next
/// begins) are one stretch. Every violation is in exactly one.
std::vector<ViolationStretch> violation_stretches(const std::vector<sessions::Violation>& violations);

}  // namespace talus::clinic
