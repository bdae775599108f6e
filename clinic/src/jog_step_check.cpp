#include "talus/clinic/jog_step_check.hpp"

#include <cmath>
#include <cstdio>

#include <QCoreApplication>

#include "talus/clinic/jog_direction.hpp"

namespace talus::clinic {
namespace {

// lupdate files free-function tr() calls under the enclosing namespace: that is their context.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::clinic", text);
}

/// How far beyond its range a breach lies (degrees, never negative).
double excess_deg(const RangeBreach& breach) {
    return breach.value_deg > breach.range.max_deg ? breach.value_deg - breach.range.max_deg
                                                   : breach.range.min_deg - breach.value_deg;
}

const RangeBreach* breach_on(const PoseVerdict& verdict, int axis) {
    for (const RangeBreach& breach : verdict.ranges) {
        if (breach.axis == axis) {
            return &breach;
        }
    }
    return nullptr;
}

JogHold range_hold(const RangeBreach& breach) {
    JogHold hold;
    hold.cause = JogHold::Cause::kClinicalRange;
    hold.axis = breach.axis;
    hold.bound_deg = breach.value_deg > breach.range.max_deg ? breach.range.max_deg : breach.range.min_deg;
    char text[160];
    std::snprintf(text, sizeof text, "the clinical range ends at %s %.1f deg",
                  jog_direction_name(jog_direction_for(hold.axis, hold.bound_deg)), std::abs(hold.bound_deg));
    hold.english = text;
    return hold;
}

}  // namespace

std::optional<JogHold> judge_jog_step(const kinematics::Mechanism& mechanism, const PoseLimits& limits,
                                      kinematics::FootSide side, const kinematics::Angles& from_rad,
                                      const kinematics::Angles& to_rad) {
    PoseLimits jog_limits = limits;
    jog_limits.pain_free.reset();
    const PoseVerdict to = judge_pose(mechanism, jog_limits, side, to_rad);
    if (to.allowed()) {
        return std::nullopt;
    }
    if (!to.reachable()) {
        return JogHold{JogHold::Cause::kMechanism, 0, 0.0,
                       "the platform cannot take that pose (" +
                           kinematics::describe(to.mechanism.violations.front()) + ")"};
    }
    const PoseVerdict from = judge_pose(mechanism, jog_limits, side, from_rad);
    if (to.condition_number && (!from.condition_number || *to.condition_number > *from.condition_number)) {
        return JogHold{JogHold::Cause::kSingularity, 0, 0.0,
                       "too close to a pose where the platform loses control of its motion"};
    }
    for (const RangeBreach& breach : to.ranges) {
        const RangeBreach* before = breach_on(from, breach.axis);
        if (!before || excess_deg(breach) > excess_deg(*before)) {
            return range_hold(breach);
        }
    }
    return std::nullopt;  // back toward what is allowed, on every axis outside it
}

device::JogStepCheck jog_step_check(kinematics::Mechanism mechanism, PoseLimits limits,
                                    kinematics::FootSide side) {
    return [mechanism = std::move(mechanism), limits = std::move(limits), side](
               const kinematics::Angles& from_rad,
               const kinematics::Angles& to_rad) -> std::optional<std::string> {
        if (const std::optional<JogHold> hold = judge_jog_step(mechanism, limits, side, from_rad, to_rad)) {
            return hold->english;
        }
        return std::nullopt;
    };
}

QString jog_hold_words(const JogHold& hold) {
    switch (hold.cause) {
        case JogHold::Cause::kClinicalRange: {
            const JogDirection direction = jog_direction_for(hold.axis, hold.bound_deg);
            return tr("Held at the end of the clinical range: %1 %2°.")
                .arg(jog_direction_words(direction))
                .arg(std::abs(hold.bound_deg), 0, 'f', 0);
        }
        case JogHold::Cause::kSingularity:
            return tr(
                "Held: further this way the platform comes too close to a position where it loses "
                "control of the motion.");
        case JogHold::Cause::kMechanism:
            return tr("Held: the platform's actuators or joints go no further this way.");
    }
    return {};
}

}  // namespace talus::clinic
