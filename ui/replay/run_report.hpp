#pragma once
// A session report as a PDF (QPdfWriter): the patient, the run and how it ended, the plan's exercises, what
// was planned and reached in each direction against the pain-free limit then in force, the pain recorded
// with the run, the events, the leg lengths commanded against measured, and the patient's ranges, pain and
// CAIT scores over time; last, in small print, the device layer's notes and the audit trail's anchor.
#include <optional>

#include <QString>

#include "talus/clinic/audit_anchor.hpp"
#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/replay.hpp"

namespace talus::ui {

/// The report's text as HTML; its charts are the images chart://lengths, chart://progress0..2 and
/// chart://outcomes, which write_run_report_pdf adds. Without `progress` (the patient's records could not be
/// read) it says what it leaves out. With `audit_end` (the database's audit trail's newest entry when the
/// report is made) it prints that anchor, so that every report handed out is a record, outside the
/// database, of how long the trail was (clinic/audit_anchor.hpp).
QString run_report_html(const sessions::RunReplay& replay,
                        const std::optional<sessions::PatientProgress>& progress,
                        const std::optional<clinic::AuditAnchor>& audit_end = std::nullopt);

/// Writes the report; returns what went wrong (nothing is left half-written at `path` then), or "".
QString write_run_report_pdf(const QString& path, const sessions::RunReplay& replay,
                             const std::optional<sessions::PatientProgress>& progress,
                             const std::optional<clinic::AuditAnchor>& audit_end = std::nullopt);

}  // namespace talus::ui
