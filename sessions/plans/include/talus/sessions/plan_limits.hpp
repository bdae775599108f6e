#pragma once
// The ranges every number of a plan must lie in, and the bounds on its size and length. check_plan
// (plan_json.hpp) refuses anything outside them, naming the field and the range, before any duration is
// turned into a count of samples or anything is allocated; docs/plan-limits.md has the table and the why.
#include <cstddef>

namespace talus::sessions {

/// rate_hz: [50, 500] Hz. The streamer plays at most 500 Hz. Below 50 Hz each setpoint steps so far ahead of
/// actuators that lag behind it (15 ms on the simulated device) that a plan near the speed limit trips the
/// streamer's 3 mm tracking bound: a plan called valid must play, so slower rates are refused.
inline constexpr double kMinRateHz = 50.0;
inline constexpr double kMaxRateHz = 500.0;
/// speed_deg_s and transition_speed_deg_s: [0.1, 120] degrees per second.
inline constexpr double kMinSpeedDegS = 0.1;
inline constexpr double kMaxSpeedDegS = 120.0;
/// accel_deg_s2 (trapezoid): [0.1, 10000] degrees per second squared.
inline constexpr double kMinAccelDegS2 = 0.1;
inline constexpr double kMaxAccelDegS2 = 10000.0;
/// Every angle (from_deg, to_deg, the ranges, the keyframes): [-90, 90] degrees.
inline constexpr double kMaxAngleDeg = 90.0;
/// repetitions and warm_up.repetitions: [1, 1000].
inline constexpr int kMaxRepetitions = 1000;
/// warm_up.range_fraction: [0.05, 1].
inline constexpr double kMinRangeFraction = 0.05;
/// hold_s and rest_s: [0, 3600] seconds.
inline constexpr double kMaxPauseS = 3600.0;
/// A plan lasts at most 4 hours, glides included; keyframe times lie in [0, 4 hours] too.
inline constexpr double kMaxPlanDurationS = 4.0 * 3600.0;
/// At most 1000 exercises, at most 10 000 keyframes in one exercise.
inline constexpr std::size_t kMaxExercises = 1000;
inline constexpr std::size_t kMaxKeyframes = 10000;
/// At most 100 000 moves in a plan (each exercise's repetitions times the moves of one repetition): what a
/// 4-hour session could hold if every move took a seventh of a second.
inline constexpr long long kMaxMoves = 100000;
/// The plan's text: `name` 1..200 characters on one line, `patient` at most 32 (as the store's patient
/// codes), `source`, `notes` and each exercise's `notes` at most 10 000 (as the store's notes), tabs and line
/// breaks allowed. No text holds a control character (C0, DEL, C1: a terminal obeys an escape sequence in a
/// name it prints) or a bidirectional embedding, override or isolate (U+202A..U+202E, U+2066..U+2069: they
/// reorder what a screen or a report shows).
inline constexpr std::size_t kMaxPlanNameCharacters = 200;
inline constexpr std::size_t kMaxPlanPatientCharacters = 32;
inline constexpr std::size_t kMaxPlanNotesCharacters = 10000;
/// A plan file is at most 16 MiB.
inline constexpr std::size_t kMaxPlanFileBytes = 16 * 1024 * 1024;

}  // namespace talus::sessions
