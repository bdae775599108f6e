#pragma once
// Chart axes with their ticks on round values: Qt Charts' default of five evenly spaced ticks over any range
// prints "0 0 1 1 1" for a 1 s axis with whole-number labels, and 188, 232, 275 for a stroke in millimetres.
class QValueAxis;

namespace talus::ui {

/// The 1, 2 or 5 times a power of ten that cuts `span` into about `parts` parts.
double round_step(double span, int parts);

/// Sets the axis to min..max with ticks every round_step(max - min, parts), anchored at zero; labels with
/// one decimal when the step is under one. The range is never shown with the old step: a 0.2 s step left
/// on while a 30-minute range is set lays out 9000 ticks and their labels (5 s for one plot update).
void set_range_with_round_ticks(QValueAxis& axis, double min, double max, int parts = 5);

}  // namespace talus::ui
