#pragma once
// Chart axes with their ticks on round values: Qt Charts' default of five evenly spaced ticks over any range
// prints "0 0 1 1 1" for a 1 s axis with whole-number labels, and 188, 232, 275 for a stroke in millimetres.
class QValueAxis;

namespace talus::ui {

/// The 1, 2 or 5 times a power of ten that cuts `span` into about `parts` parts.
double round_step(double span, int parts);

/// Ticks every round_step(max - min, parts), anchored at zero; labels with one decimal when the step is
/// under one. Call after the axis range changes.
void use_round_ticks(QValueAxis& axis, int parts = 5);

}  // namespace talus::ui
