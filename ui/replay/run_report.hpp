#pragma once
// A session report as a PDF (QPdfWriter): the patient, the run and how it ended, the plan's exercises, the
// events, the leg lengths commanded against measured, and the patient's ranges over time.
#include <optional>

#include <QString>

#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/replay.hpp"

namespace talus::ui {

/// Writes the report; returns what went wrong (nothing is left half-written at `path` then), or "".
QString write_run_report_pdf(const QString& path, const sessions::RunReplay& replay,
                             const std::optional<sessions::PatientProgress>& progress);

}  // namespace talus::ui
