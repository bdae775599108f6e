#include "patients/rom_assessment_editor.hpp"

#include <cmath>

#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

#include "common/enter_submits.hpp"
#include "common/key_bindings.hpp"
#include "common/run_wording.hpp"

namespace talus::ui {

namespace {

constexpr double kNotMeasured = -1.0;

QString range_text(const kinematics::AngleRange& range) {
    return QStringLiteral("%1° / %2°")
        .arg(std::abs(range.max_deg), 0, 'f', 0)
        .arg(std::abs(range.min_deg), 0, 'f', 0);
}

}  // namespace

RomAssessmentEditor::RomAssessmentEditor(QWidget* parent) : QWidget(parent) {
    auto* grid = new QGridLayout();
    for (int direction = 0; direction < kDirections; ++direction) {
        auto* box = new QDoubleSpinBox(this);
        // The minimum stands for "not measured" and shows as a dash, so that a field is empty until typed.
        box->setRange(kNotMeasured, 90.0);
        box->setSpecialValueText(QStringLiteral("—"));
        box->setValue(kNotMeasured);
        box->setDecimals(0);
        box->setSuffix(QStringLiteral("°"));
        boxes_[direction] = box;
        box_labels_[direction] = new QLabel(this);
        // Each movement's two directions side by side: up/down, out/in, away/towards.
        const int row = direction / 2;
        const int column = (direction % 2) * 2;
        grid->addWidget(box_labels_[direction], row, column);
        grid->addWidget(box, row, column + 1);
    }
    notes_ = new QLineEdit(this);
    record_ = new QPushButton(this);
    history_ = new QTableWidget(0, 6, this);
    history_->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    history_->verticalHeader()->hide();
    history_->setEditTriggers(QAbstractItemView::NoEditTriggers);
    history_->setMaximumHeight(130);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    intro_ = new QLabel(this);
    layout->addWidget(intro_);
    layout->addLayout(grid);
    layout->addWidget(notes_);
    layout->addWidget(record_);
    layout->addWidget(history_);
    connect(record_, &QPushButton::clicked, this, &RomAssessmentEditor::record_requested);
    bind_keys(*record_, KeyAction::kRecordAssessment);
    new EnterSubmits(this, {boxes_[0], boxes_[1], boxes_[2], boxes_[3], boxes_[4], boxes_[5], notes_},
                     [this] { emit record_requested(); });
    history_->setTabKeyNavigation(false);  // Tab leaves the history for the next control
    retranslate();
}

void RomAssessmentEditor::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void RomAssessmentEditor::retranslate() {
    const std::array<QString, kDirections> labels{tr("Dorsiflexion"), tr("Plantarflexion"), tr("Eversion"),
                                                  tr("Inversion"),    tr("Abduction"),      tr("Adduction")};
    for (int direction = 0; direction < kDirections; ++direction) {
        box_labels_[direction]->setText(labels[direction]);
        boxes_[direction]->setAccessibleName(labels[direction]);
    }
    intro_->setText(tr("Pain-free range, in degrees from neutral:"));
    notes_->setPlaceholderText(tr("How it was measured, pain reported, ..."));
    record_->setText(tr("&Record assessment"));
    history_->setHorizontalHeaderLabels({tr("Assessed"), tr("Dorsi / plantar"), tr("Ever / inver"),
                                         tr("Abd / add"), tr("Note"), tr("Source")});
}

QString RomAssessmentEditor::source_text(const sessions::AssessmentOrigin& origin) {
    if (origin.source == sessions::AssessmentSource::kManual) {
        return tr("Goniometer");
    }
    return tr("Device, jogged at %1°/s").arg(origin.jog_speed_deg_s.value_or(0.0), 0, 'f', 0);
}

void RomAssessmentEditor::set_assessments(const std::vector<sessions::RomAssessment>& assessments) {
    history_->setRowCount(static_cast<int>(assessments.size()));
    // Newest on top: that is the one plans are validated against.
    for (std::size_t i = 0; i < assessments.size(); ++i) {
        const sessions::RomAssessment& assessment = assessments[assessments.size() - 1 - i];
        const int row = static_cast<int>(i);
        history_->setItem(row, 0, new QTableWidgetItem(iso_to_local_text(assessment.assessed_at)));
        history_->setItem(row, 1, new QTableWidgetItem(range_text(assessment.pain_free.dorsiflexion)));
        history_->setItem(row, 2, new QTableWidgetItem(range_text(assessment.pain_free.eversion)));
        history_->setItem(row, 3, new QTableWidgetItem(range_text(assessment.pain_free.abduction)));
        history_->setItem(row, 4, new QTableWidgetItem(QString::fromStdString(assessment.notes)));
        history_->setItem(row, 5, new QTableWidgetItem(source_text(assessment.origin)));
        for (int column = 0; column < 6; ++column) {
            history_->item(row, column)->setToolTip(QString::fromStdString(assessment.notes));
        }
    }
    for (QDoubleSpinBox* box : boxes_) {
        box->setValue(kNotMeasured);
    }
    notes_->clear();
}

QStringList RomAssessmentEditor::unmeasured() const {
    QStringList names;
    for (int direction = 0; direction < kDirections; ++direction) {
        if (boxes_[direction]->value() <= kNotMeasured) {
            names << box_labels_[direction]->text();
        }
    }
    return names;
}

std::optional<kinematics::RangeOfMotion> RomAssessmentEditor::range() const {
    if (!unmeasured().isEmpty()) {
        return std::nullopt;
    }
    kinematics::RangeOfMotion range;
    range.dorsiflexion = {-boxes_[kPlantarflexion]->value(), boxes_[kDorsiflexion]->value()};
    range.eversion = {-boxes_[kInversion]->value(), boxes_[kEversion]->value()};
    range.abduction = {-boxes_[kAdduction]->value(), boxes_[kAbduction]->value()};
    return range;
}

QString RomAssessmentEditor::notes() const {
    return notes_->text().trimmed();
}

}  // namespace talus::ui
