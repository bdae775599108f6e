#include "replay/run_report.hpp"

#include <unistd.h>

#include <vector>

#include <QChart>
#include <QCoreApplication>
#include <QFile>
#include <QPageSize>
#include <QPdfWriter>
#include <QTextDocument>
#include <QUrl>

#include "charts/leg_length_chart.hpp"
#include "charts/outcome_progress_chart.hpp"
#include "charts/range_progress_chart.hpp"
#include "common/clinical_labels.hpp"
#include "common/event_wording.hpp"
#include "common/exercise_wording.hpp"
#include "common/run_wording.hpp"
#include "replay/run_pain_wording.hpp"
#include "replay/run_summary_model.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/sessions/private_files.hpp"
#include "talus/sessions/run_summary.hpp"

namespace talus::ui {

namespace {

const QSize kChartImageSize(1000, 420);

// lupdate files free-function tr() calls under the enclosing namespace, so that is the context the .ts
// files hold these messages in; looking them up anywhere else leaves them in English.
QString tr(const char* text) {
    return QCoreApplication::translate("talus::ui", text);
}

QImage length_chart_image(const sessions::RunReplay& replay) {
    std::vector<double> commanded_time;
    std::vector<kinematics::LegLengths> commanded;
    std::vector<double> measured_time;
    std::vector<kinematics::LegLengths> measured;
    for (const sessions::ReplaySample& sample : replay.samples()) {
        commanded_time.push_back(sample.commanded.t_s);
        commanded.push_back(sample.commanded.lengths_m);
        if (sample.measured_lengths_m) {
            measured_time.push_back(sample.commanded.t_s);
            measured.push_back(*sample.measured_lengths_m);
        }
    }
    LegLengthChart chart;
    chart.chart()->setTitle(tr("Leg lengths, commanded (solid) and measured (dotted)"));
    chart.resize(kChartImageSize);
    chart.set_stroke_limits(replay.profile().stroke_min_m, replay.profile().stroke_max_m);
    chart.set_commanded(commanded_time, commanded);
    chart.set_measured(measured_time, measured);
    return chart.grab().toImage();
}

QImage progress_chart_image(const sessions::PatientProgress& progress, int axis) {
    RangeProgressChart chart;
    chart.resize(kChartImageSize);
    chart.set_progress(progress);
    chart.set_axis(axis);
    return chart.grab().toImage();
}

QImage outcome_chart_image(const sessions::PatientProgress& progress) {
    OutcomeProgressChart chart;
    chart.resize(kChartImageSize);
    chart.set_progress(progress);
    return chart.grab().toImage();
}

/// The report's charts, in the document's units: narrow enough that a page holds two.
constexpr int kChartWidth = 560;

/// A chart as one image with its heading drawn in it (the chart's title): the layout moves an image to the
/// next page whole, where a heading of its own could be left alone at the foot of a page.
QString chart_image(const QString& name) {
    return QStringLiteral("<p style='margin-top: 8px'><img src='chart://%1' width='%2'></p>")
        .arg(name)
        .arg(kChartWidth);
}

QString cell(const QString& text) {
    return QStringLiteral("<td>%1</td>").arg(text.toHtmlEscaped());
}

/// The run's events of one audience as a table (the clinical ones, or the device layer's engineering
/// notes); empty when there are none.
QString events_table(const sessions::RunReplay& replay, bool device_details) {
    QString rows;
    const kinematics::FootSide side = replay.run().side.value_or(kinematics::FootSide::kRight);
    for (const sessions::StoredEvent& stored : replay.events()) {
        if ((stored.event.kind == sessions::EventKind::kDevice) != device_details) {
            continue;
        }
        rows += QStringLiteral("<tr>%1%2%3</tr>")
                    .arg(cell(clock_text(stored.event.t_s)), cell(event_label(stored.event.kind)),
                         cell(event_words(stored.event, side)));
    }
    return rows.isEmpty()
               ? QString()
               : QStringLiteral("<table cellpadding='3' border='1' cellspacing='0'>%1</table>").arg(rows);
}

/// Planned, reached and the pain-free limit, one row per direction (RunSummaryModel's words).
QString reach_table(const sessions::RunSummary& summary) {
    QString rows = QStringLiteral("<tr>");
    for (int column = 0; column < RunSummaryModel::kColumnCount; ++column) {
        rows += QStringLiteral("<th>%1</th>")
                    .arg(RunSummaryModel::header_text(static_cast<RunSummaryModel::Column>(column))
                             .toHtmlEscaped());
    }
    rows += QStringLiteral("</tr>");
    for (const sessions::DirectionSummary& direction : summary.directions) {
        rows += QStringLiteral("<tr>");
        for (int column = 0; column < RunSummaryModel::kColumnCount; ++column) {
            rows += cell(RunSummaryModel::cell_text(direction, static_cast<RunSummaryModel::Column>(column),
                                                    summary.reached_from_measured));
        }
        rows += QStringLiteral("</tr>");
    }
    return QStringLiteral("<table cellpadding='3' border='1' cellspacing='0'>%1</table>").arg(rows);
}

QString paragraphs(const QStringList& lines) {
    QString html;
    for (const QString& line : lines) {
        html += QStringLiteral("<p>%1</p>").arg(line.toHtmlEscaped());
    }
    return html;
}

}  // namespace

QString run_report_html(const sessions::RunReplay& replay,
                        const std::optional<sessions::PatientProgress>& progress,
                        const std::optional<clinic::AuditAnchor>& audit_end) {
    const sessions::RunRecord& run = replay.run();
    QString html = QStringLiteral("<h1>%1</h1>").arg(tr("Session report").toHtmlEscaped());
    html += QStringLiteral("<table cellpadding='3'>");
    auto row = [&html](const QString& label, const QString& value) {
        html += QStringLiteral("<tr><td><b>%1</b></td>%2</tr>").arg(label.toHtmlEscaped(), cell(value));
    };
    if (progress) {
        const sessions::Patient& patient = progress->patient;
        row(tr("Patient"), QStringLiteral("%1 %2").arg(QString::fromStdString(patient.code),
                                                       QString::fromStdString(patient.name)));
        if (!patient.sport.empty()) {
            row(tr("Sport"), QString::fromStdString(patient.sport));
        }
    } else {
        row(tr("Patient"), QString::fromStdString(run.patient_code));
    }
    row(tr("Run"), QString::number(run.id));
    row(tr("Plan"), QString::fromStdString(run.plan_name));
    row(tr("Device"), QStringLiteral("%1 (%2)").arg(QString::fromStdString(run.device),
                                                    QString::fromStdString(replay.profile().name)));
    row(tr("Started"), iso_to_local_text(run.started_at));
    row(tr("Ended"), run.ended_at ? iso_to_local_text(*run.ended_at) : tr("not recorded"));
    row(tr("Outcome"), outcome_label(run.outcome));
    row(tr("Run by"),
        run.user_name ? QString::fromStdString(*run.user_name) : tr("not recorded (no accounts)"));
    row(tr("Duration"), clock_text(replay.duration_s()));
    row(tr("Samples"), QString::number(replay.samples().size()));
    if (audit_end) {
        // On the first page, where a copy handed out keeps it: the trail's length, outside the database.
        row(tr("Audit trail"),
            tr("ended at entry %1 (hash %2) when this report was made; an administrator checks that no entry "
               "after it was removed with “talus-cli audit verify --anchor %1:%2”")
                .arg(audit_end->id)
                .arg(QString::fromStdString(audit_end->hash)));
    }
    html += QStringLiteral("</table>");

    html += QStringLiteral("<h2>%1</h2><ol>").arg(tr("Exercises").toHtmlEscaped());
    for (const sessions::Exercise& exercise : replay.plan().exercises) {
        html += QStringLiteral("<li>%1</li>").arg(exercise_summary(exercise).toHtmlEscaped());
    }
    html += QStringLiteral("</ol>");

    if (progress) {
        const sessions::RunSummary summary =
            sessions::summarize_run(replay.plan(), run.id, run.started_at, *progress);
        html += QStringLiteral("<h2>%1</h2>").arg(tr("Planned and reached").toHtmlEscaped());
        html += reach_table(summary) + paragraphs({assessment_in_force_text(summary)});
        html += QStringLiteral("<h2>%1</h2>").arg(tr("Pain").toHtmlEscaped());
        html += paragraphs(run_pain_lines(summary));
    } else {
        html +=
            paragraphs({tr("The patient's records could not be read: the planned and reached ranges and "
                           "the pain are left out of this report.")});
    }

    html += QStringLiteral("<h2>%1</h2>").arg(tr("Events").toHtmlEscaped());
    const QString clinical_events = events_table(replay, false);
    html += clinical_events.isEmpty()
                ? QStringLiteral("<p>%1</p>").arg(tr("None: the run went as planned.").toHtmlEscaped())
                : clinical_events;
    html += chart_image(QStringLiteral("lengths"));
    if (progress) {
        for (int axis = 0; axis < 3; ++axis) {
            html += chart_image(QStringLiteral("progress%1").arg(axis));  // each titled with its movement
        }
        html += chart_image(QStringLiteral("outcomes"));
    }
    // The engineers' part last, in small print: what the clinician reads comes first and whole.
    if (const QString device_events = events_table(replay, true); !device_events.isEmpty()) {
        html += QStringLiteral("<h2>%1</h2><p>%2</p><div style='font-size: 7pt'>%3</div>")
                    .arg(tr("Device details").toHtmlEscaped(),
                         tr("What the device layer noted during the run, for the engineer who looks after "
                            "the platform.")
                             .toHtmlEscaped(),
                         device_events);
    }
    return html;
}

QString write_run_report_pdf(const QString& path, const sessions::RunReplay& replay,
                             const std::optional<sessions::PatientProgress>& progress,
                             const std::optional<clinic::AuditAnchor>& audit_end) {
    QTextDocument document;
    document.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("chart://lengths")),
                         length_chart_image(replay));
    if (progress) {
        for (int axis = 0; axis < 3; ++axis) {
            document.addResource(QTextDocument::ImageResource,
                                 QUrl(QStringLiteral("chart://progress%1").arg(axis)),
                                 progress_chart_image(*progress, axis));
        }
        document.addResource(QTextDocument::ImageResource, QUrl(QStringLiteral("chart://outcomes")),
                             outcome_chart_image(*progress));
    }
    document.setHtml(run_report_html(replay, progress, audit_end));

    // Written beside the target, then renamed over it: a failure never leaves half a report at `path`.
    const QString temporary = path + QStringLiteral(".writing");
    {
        // Created owner-only before a byte is written: a report is health data, like the database.
        int descriptor = -1;
        try {
            descriptor = sessions::create_private_file(temporary.toStdString());
        } catch (const std::exception&) {
            return tr("The report could not be written to %1.").arg(path);
        }
        QFile file;
        if (!file.open(descriptor, QIODevice::WriteOnly, QFileDevice::AutoCloseHandle)) {
            ::close(descriptor);
            QFile::remove(temporary);
            return tr("The report could not be written to %1.").arg(path);
        }
        QPdfWriter writer(&file);
        writer.setPageSize(QPageSize(QPageSize::A4));
        writer.setResolution(150);
        writer.setTitle(QStringLiteral("Talus session report, run %1").arg(replay.run().id));
        writer.setCreator(QStringLiteral("Talus"));
        document.print(&writer);
    }
    QFile written(temporary);
    if (!written.exists() || written.size() == 0) {
        QFile::remove(temporary);
        return tr("The report could not be written to %1.").arg(path);
    }
    QFile::remove(path);
    if (!QFile::rename(temporary, path)) {
        return tr("The report could not be moved to %1 (it is in %2).").arg(path, temporary);
    }
    return {};
}

}  // namespace talus::ui
