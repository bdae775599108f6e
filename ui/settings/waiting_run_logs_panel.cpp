#include "settings/waiting_run_logs_panel.hpp"

#include <algorithm>
#include <optional>
#include <vector>

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QPushButton>
#include <QStringList>
#include <QTableView>
#include <QVBoxLayout>

#include "settings/waiting_run_log_model.hpp"
#include "talus/clinic/clinic.hpp"

namespace talus::ui {

WaitingRunLogsPanel::WaitingRunLogsPanel(clinic::Clinic& clinic, QWidget* parent)
    : QGroupBox(parent),
      clinic_(clinic),
      model_(new WaitingRunLogModel(this)),
      table_(new QTableView(this)),
      summary_(new QLabel(this)),
      import_(new QPushButton(this)),
      look_again_(new QPushButton(this)),
      message_(new QLabel(this)),
      message_words_(message_) {
    setObjectName(QStringLiteral("waiting_run_logs_panel"));
    auto* layout = new QVBoxLayout(this);
    summary_->setObjectName(QStringLiteral("waiting_run_logs_summary"));
    summary_->setWordWrap(true);
    layout->addWidget(summary_);
    table_->setObjectName(QStringLiteral("waiting_run_logs"));
    table_->setModel(model_);
    table_->setSelectionBehavior(QAbstractItemView::SelectRows);
    table_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table_->verticalHeader()->hide();
    table_->horizontalHeader()->setStretchLastSection(true);
    table_->setMaximumHeight(130);
    layout->addWidget(table_);
    auto* buttons = new QHBoxLayout;
    import_->setObjectName(QStringLiteral("import_run_logs"));
    look_again_->setObjectName(QStringLiteral("look_for_run_logs"));
    buttons->addWidget(look_again_);
    buttons->addStretch(1);
    buttons->addWidget(import_);
    layout->addLayout(buttons);
    message_->setObjectName(QStringLiteral("waiting_run_logs_message"));
    message_->setWordWrap(true);
    message_->setTextFormat(Qt::PlainText);
    layout->addWidget(message_);
    connect(import_, &QPushButton::clicked, this, &WaitingRunLogsPanel::import_selected);
    connect(look_again_, &QPushButton::clicked, this, [this] {
        message_words_.clear();
        refresh();
    });
    connect(&clinic_, &clinic::Clinic::database_changed, this, [this] {
        message_words_.clear();
        refresh();
    });
    // A run that ends may have left a file; one that begins makes its own file not importable.
    connect(&clinic_, &clinic::Clinic::runs_changed, this, &WaitingRunLogsPanel::refresh);
    retranslate();
    refresh();
}

void WaitingRunLogsPanel::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QGroupBox::changeEvent(event);
}

void WaitingRunLogsPanel::showEvent(QShowEvent* event) {
    refresh();
    QGroupBox::showEvent(event);
}

void WaitingRunLogsPanel::retranslate() {
    setTitle(tr("Run logs waiting outside the database"));
    import_->setText(tr("&Import into their runs"));
    import_->setToolTip(tr("The selected logs, or all of them when none is selected."));
    look_again_->setText(tr("Look a&gain"));
    model_->retranslate();
    show_summary();
    message_words_.reword();
}

int WaitingRunLogsPanel::refresh() {
    std::vector<clinic::WaitingRunLog> logs;
    if (clinic_.store() != nullptr) {
        logs = clinic::waiting_run_logs(*clinic_.store(), clinic_.run_in_progress());
    }
    const int count = static_cast<int>(logs.size());
    // A run still writing its file (a database away now, mid-run) is the Run screen's to show; the notice
    // is for what waits on the clinician.
    const auto left =
        static_cast<int>(std::count_if(logs.begin(), logs.end(), [](const clinic::WaitingRunLog& log) {
            using Blocker = clinic::WaitingRunLog::Blocker;
            return log.blocker() != Blocker::kStillWritten && log.blocker() != Blocker::kRunPlaying;
        }));
    model_->set_logs(std::move(logs));
    table_->resizeColumnsToContents();
    show_summary();
    emit waiting_changed(left);
    return count;
}

void WaitingRunLogsPanel::show_summary() {
    const int count = model_->rowCount();
    table_->setVisible(count > 0);
    import_->setVisible(count > 0);
    summary_->setText(count == 0
                          ? tr("No run log waits: every run's rows are in the database.")
                          : tr("%n run log(s) could not be written to the database during their runs and "
                               "were saved on this computer instead. Import them to make them part of "
                               "their runs (replay, reports, progress).",
                               nullptr, count));
}

void WaitingRunLogsPanel::import_selected() {
    sessions::SessionStore* store = clinic_.store();
    if (store == nullptr || model_->rowCount() == 0) {
        return;
    }
    // An import of a long run takes seconds on this thread, which also reads the emergency stop's keys.
    if (const QString why = clinic_.why_settings_must_wait(); !why.isEmpty()) {
        message_->setStyleSheet(QStringLiteral("QLabel { color: #b3261e; }"));
        message_words_.show(
            [this] { return tr("Not imported now: %1.").arg(clinic_.why_settings_must_wait()); });
        return;
    }
    std::vector<int> rows;
    for (const QModelIndex& index : table_->selectionModel()->selectedRows()) {
        rows.push_back(index.row());
    }
    if (rows.empty()) {
        for (int row = 0; row < model_->rowCount(); ++row) {
            rows.push_back(row);
        }
    }
    // Each import is whole or nothing; one refused does not hold back the others.
    std::vector<clinic::RunLogImportAttempt> attempts;
    for (const int row : rows) {
        attempts.push_back(clinic::try_import_waiting_run_log(*store, model_->log(row)));
    }
    show_attempts(std::move(attempts));
}

int WaitingRunLogsPanel::import_all_ready() {
    sessions::SessionStore* store = clinic_.store();
    // Never while the device can move: the import runs on the thread that reads the emergency stop's keys.
    if (store == nullptr || !clinic_.why_settings_must_wait().isEmpty()) {
        return 0;
    }
    std::vector<clinic::RunLogImportAttempt> attempts;
    try {
        for (clinic::WaitingRunLog& log : clinic::waiting_run_logs(*store, clinic_.run_in_progress())) {
            // Not news every time: what cannot be imported yet (a run still writing), or was refused before.
            if (log.blocker() != clinic::WaitingRunLog::Blocker::kNone ||
                refused_on_their_own_.contains(log.file.file)) {
                continue;
            }
            clinic::RunLogImportAttempt attempt = clinic::try_import_waiting_run_log(*store, std::move(log));
            if (!attempt.imported) {
                refused_on_their_own_.insert(attempt.log.file.file);  // the clinician may still try it
            }
            attempts.push_back(std::move(attempt));
        }
    } catch (const std::exception&) {
        return 0;  // the database cannot even be asked now: the next try will tell
    }
    const auto imported = static_cast<int>(
        std::count_if(attempts.begin(), attempts.end(),
                      [](const clinic::RunLogImportAttempt& a) { return a.imported.has_value(); }));
    if (!attempts.empty()) {
        show_attempts(std::move(attempts));
    }
    return imported;
}

void WaitingRunLogsPanel::show_attempts(std::vector<clinic::RunLogImportAttempt> attempts) {
    const bool problem =
        std::any_of(attempts.begin(), attempts.end(), [](const clinic::RunLogImportAttempt& a) {
            return !a.imported || !a.imported->file_not_removed.empty();
        });
    message_->setStyleSheet(problem ? QStringLiteral("QLabel { color: #b3261e; }") : QString());
    message_words_.show([attempts = std::move(attempts)] {
        QStringList said;
        for (const clinic::RunLogImportAttempt& attempt : attempts) {
            if (!attempt.imported) {
                said << tr("Not imported: %1").arg(QString::fromStdString(attempt.refusal));
                continue;
            }
            const sessions::RecoveredRows& rows = attempt.imported->rows;
            said << tr("Run %1: %2 samples, %3 measurements and %4 events added.")
                        .arg(rows.run_id)
                        .arg(rows.samples)
                        .arg(rows.measurements)
                        .arg(rows.events);
            if (rows.samples_there + rows.measurements_there + rows.events_there > 0) {
                said << tr("(%1 samples, %2 measurements and %3 events of its file were in the database "
                           "already.)")
                            .arg(rows.samples_there)
                            .arg(rows.measurements_there)
                            .arg(rows.events_there);
            }
            if (!attempt.imported->file_not_removed.empty()) {
                said << QString::fromStdString(attempt.imported->file_not_removed);
            }
        }
        return said.join(QLatin1Char('\n'));
    });
    clinic_.notify_runs_changed();  // the run table, the replay and the progress read the new rows
    refresh();
}

}  // namespace talus::ui
