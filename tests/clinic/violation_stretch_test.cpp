// Violations over the same seconds are one stretch with every cause; separate seconds, separate stretches.
#include "talus/clinic/violation_stretch.hpp"

#include <gtest/gtest.h>

namespace talus::clinic {
namespace {

sessions::Violation broken(sessions::Limit limit, double start_s, double end_s) {
    sessions::Violation violation;
    violation.limit = limit;
    violation.start_s = start_s;
    violation.end_s = end_s;
    return violation;
}

TEST(ViolationStretches, OverlappingLimitsAreOneStretchWithEveryCause) {
    using sessions::Limit;
    // As validation lists them: by limit, each limit's runs in time.
    const std::vector<sessions::Violation> violations{
        broken(Limit::kPatientRange, 10.0, 14.0),   broken(Limit::kPatientRange, 30.0, 34.0),
        broken(Limit::kClinicalRange, 11.0, 13.0),  broken(Limit::kClinicalRange, 31.0, 33.0),
        broken(Limit::kSphericalJoint, 13.5, 15.0), broken(Limit::kActuatorSpeed, 50.0, 50.1)};
    const std::vector<ViolationStretch> stretches = violation_stretches(violations);
    ASSERT_EQ(stretches.size(), 3u);
    EXPECT_DOUBLE_EQ(stretches[0].start_s, 10.0);
    EXPECT_DOUBLE_EQ(stretches[0].end_s, 15.0);
    EXPECT_EQ(stretches[0].causes, (std::vector<std::size_t>{0, 2, 4}));
    EXPECT_EQ(stretches[1].causes, (std::vector<std::size_t>{1, 3}));
    EXPECT_EQ(stretches[2].causes, (std::vector<std::size_t>{5}));
    EXPECT_TRUE(violation_stretches({}).empty());
}

TEST(ViolationStretches, AStretchThatEndsWhereTheNextBeginsIsTheSameStretch) {
    using sessions::Limit;
    const std::vector<ViolationStretch> stretches =
        violation_stretches({broken(Limit::kStrokeMax, 1.0, 2.0), broken(Limit::kPatientRange, 2.0, 3.0),
                             broken(Limit::kStrokeMax, 3.01, 4.0)});
    ASSERT_EQ(stretches.size(), 2u);
    EXPECT_EQ(stretches[0].causes, (std::vector<std::size_t>{0, 1}));
    EXPECT_DOUBLE_EQ(stretches[0].end_s, 3.0);
}

}  // namespace
}  // namespace talus::clinic
