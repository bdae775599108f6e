#include "composer/composer_screen.hpp"

#include <algorithm>
#include <exception>
#include <variant>

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSpinBox>
#include <QSplitter>
#include <QTabWidget>
#include <QVBoxLayout>

#include "charts/bounded_trace_chart.hpp"
#include "charts/leg_length_chart.hpp"
#include "common/dialog_guard.hpp"
#include "common/exercise_wording.hpp"
#include "common/flow_layout.hpp"
#include "common/key_bindings.hpp"
#include "common/split_on_first_show.hpp"
#include "composer/exercise_editor.hpp"
#include "composer/exercise_list_model.hpp"
#include "composer/plan_checker.hpp"
#include "composer/session_timeline.hpp"
#include "talus/clinic/clinic.hpp"
#include "talus/clinic/plan_document.hpp"
#include "talus/clinic/violation_stretch.hpp"
#include "talus/sessions/apply_suggestion.hpp"
#include "talus/sessions/plan_limits.hpp"
#include "view3d/platform_view.hpp"
#include "view3d/playback_bar.hpp"
#include "view3d/pose_playback.hpp"

namespace talus::ui {

namespace {

/// Where a new exercise starts: a gentle dorsiflexion that any profile and patient should allow.
sessions::Exercise default_exercise() {
    return {.movement = sessions::Movement::kDorsiflexion,
            .from_deg = -10.0,
            .to_deg = 10.0,
            .speed_deg_s = 10.0,
            .repetitions = 5,
            .hold_s = 1.0,
            .rest_s = 5.0};
}

/// Scrolls its widget up and down only: as wide as the widget needs, as short as the screen needs.
class VerticalScrollArea : public QScrollArea {
  public:
    VerticalScrollArea(QWidget* parent, int minimum_height)
        : QScrollArea(parent), minimum_height_(minimum_height) {
        setWidgetResizable(true);
        setFrameShape(QFrame::NoFrame);
        setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    }
    QSize minimumSizeHint() const override {
        const int width = widget() != nullptr ? widget()->minimumSizeHint().width() : 0;
        return {width + verticalScrollBar()->sizeHint().width(), minimum_height_};
    }
    QSize sizeHint() const override {
        const QSize wanted = widget() != nullptr ? widget()->sizeHint() : QSize();
        return {wanted.width() + verticalScrollBar()->sizeHint().width(), wanted.height()};
    }

  private:
    int minimum_height_;
};

}  // namespace

ComposerScreen::ComposerScreen(clinic::Clinic& clinic, clinic::PlanDocument& document, QWidget* parent)
    : QWidget(parent), clinic_(clinic), document_(document) {
    model_ = new ExerciseListModel(document_, this);
    checker_ = new PlanChecker(this);
    playback_ = new PosePlayback(this);

    editor_ = new ExerciseEditor(this);
    view_ = new PlatformView(this);
    view_->set_mechanism(clinic_.mechanism());
    playback_bar_ = new PlaybackBar(playback_, this);
    chart_ = new LegLengthChart(this);
    force_chart_ = new BoundedTraceChart(this);
    ankle_shift_chart_ = new BoundedTraceChart(this);
    // One plot at a time beside the findings: three would squeeze each below readable at 1280x800.
    chart_tabs_ = new QTabWidget(this);
    chart_tabs_->addTab(chart_, QString());
    chart_tabs_->addTab(force_chart_, QString());
    chart_tabs_->addTab(ankle_shift_chart_, QString());

    auto* view_column = new QWidget(this);
    auto* view_layout = new QVBoxLayout(view_column);
    view_layout->setContentsMargins(0, 0, 0, 0);
    view_layout->addWidget(view_, 1);
    view_layout->addWidget(playback_bar_);

    editor_group_ = new QGroupBox(this);
    auto* editor_group = editor_group_;
    // The form scrolls rather than make the screen taller than the clinic's 800 px.
    auto* editor_scroll = new VerticalScrollArea(editor_group, 120);
    editor_scroll->setWidget(editor_);
    auto* editor_layout = new QVBoxLayout(editor_group);
    editor_layout->setContentsMargins(4, 4, 4, 4);
    editor_layout->addWidget(editor_scroll);

    // The list as wide as its buttons, the form as its fields, the 3D view the rest; the findings and the
    // plot alike.
    auto* top = new QSplitter(Qt::Horizontal, this);
    top->addWidget(build_exercise_list());
    top->addWidget(editor_group);
    top->addWidget(view_column);
    split_on_first_show(*top, {310, 420, 550});

    auto* bottom = new QSplitter(Qt::Horizontal, this);
    bottom->addWidget(build_validation_panel());
    bottom->addWidget(chart_tabs_);
    split_on_first_show(*bottom, {1, 1});

    auto* body = new QSplitter(Qt::Vertical, this);
    body->addWidget(top);
    body->addWidget(bottom);
    // In proportion at any window size: with stretch factors only, the plots below keep their small size
    // hint and a tall window's extra height all goes to the panes above.
    split_on_first_show(*body, {2, 1});

    auto* layout = new QVBoxLayout(this);
    layout->addWidget(build_file_bar());
    layout->addWidget(build_plan_settings());
    layout->addWidget(body, 1);

    const auto show_plan = [this] {
        show_plan_settings();
        show_current_exercise();
        update_buttons();
        request_check();
    };
    connect(model_, &ExerciseListModel::plan_changed, this, show_plan);
    // A whole-plan change (undo of a template, a fix, a settings edit) resets the list: keep the selection.
    connect(model_, &QAbstractItemModel::modelAboutToBeReset, this,
            [this] { row_before_reset_ = current_row(); });
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        if (model_->exercise_count() > 0) {
            select_row(std::clamp(row_before_reset_, 0, model_->exercise_count() - 1));
        }
    });
    connect(editor_, &ExerciseEditor::edited, this,
            [this](const sessions::Exercise& exercise, const QString& field) {
                const int row = current_row();
                if (row >= 0) {
                    document_.edit_exercise(row, exercise, field,
                                            tr("Change %1 of exercise %2").arg(field).arg(row + 1));
                }
            });
    connect(checker_, &PlanChecker::checking, this, [this] {
        status_words_.show([] { return tr("Checking every pose…"); });
        update_buttons();
    });
    connect(checker_, &PlanChecker::checked, this, &ComposerScreen::show_check);
    connect(timeline_, &SessionTimeline::violation_clicked, this, &ComposerScreen::select_violation);
    connect(timeline_, &SessionTimeline::time_clicked, playback_, &PosePlayback::seek);
    connect(playback_, &PosePlayback::position_changed, timeline_, &SessionTimeline::set_playback_time);
    connect(playback_, &PosePlayback::pose_changed, view_, &PlatformView::set_commanded);
    connect(&document_, &clinic::PlanDocument::clean_changed, this, &ComposerScreen::update_title);
    connect(&document_, &clinic::PlanDocument::undo_state_changed, this, &ComposerScreen::show_undo_state);
    // The preview's "Reachable" means what validation would accept: the profile's and the patient's ranges.
    view_->set_pose_limits(clinic_.pose_limits());
    view_->set_foot(clinic_.planning_side());
    view_->set_ankle_axis_height(clinic_.ankle_axis_height_m());
    connect(&clinic_, &clinic::Clinic::profile_changed, this, [this] {
        view_->set_mechanism(clinic_.mechanism());
        view_->set_pose_limits(clinic_.pose_limits());
        view_->set_ankle_axis_height(clinic_.ankle_axis_height_m());
        request_check();
    });
    connect(&clinic_, &clinic::Clinic::patient_changed, this, [this] {
        reload_stored_plans();
        view_->set_pose_limits(clinic_.pose_limits());
        view_->set_foot(clinic_.planning_side());
        view_->set_ankle_axis_height(clinic_.ankle_axis_height_m());
        request_check();  // the patient's own range narrows what is allowed, their foot mirrors the plan
    });
    // An edited patient may have another ankle axis height: the plan is checked again for it.
    connect(&clinic_, &clinic::Clinic::patients_changed, this, [this] {
        view_->set_ankle_axis_height(clinic_.ankle_axis_height_m());
        request_check();
    });
    connect(&clinic_, &clinic::Clinic::assessments_changed, this, [this] {
        view_->set_pose_limits(clinic_.pose_limits());
        request_check();
    });
    find_templates();
    reload_stored_plans();
    show_plan();  // whatever the document holds, from the start
    show_undo_state();
    update_title();
    retranslate();
}

void ComposerScreen::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ComposerScreen::retranslate() {
    templates_->setToolTip(tr("Protocol templates shipped with the console"));
    start_from_template_->setText(tr("Start from &template"));
    new_empty_plan_->setText(tr("&New empty plan"));
    open_file_->setText(tr("&Open file…"));
    save_file_->setText(tr("&Save file…"));
    stored_plans_->setToolTip(tr("Plans saved for this patient"));
    open_stored_->setText(tr("Op&en"));
    save_stored_->setText(tr("Save for &patient"));
    undo_button_->setText(tr("Un&do"));
    redo_button_->setText(tr("&Redo"));
    plan_name_label_->setText(tr("Plan name"));
    rate_label_->setText(tr("Rate"));
    glide_label_->setText(tr("Glide speed between exercises"));
    warm_up_->setText(tr("Warm-up"));
    warm_up_repetitions_->setSuffix(tr(" reps"));
    warm_up_fraction_->setSuffix(tr(" % of range"));
    exercises_group_->setTitle(tr("Exercises"));
    add_->setText(tr("&Add"));
    duplicate_->setText(tr("Dup&licate"));
    remove_->setText(tr("Re&move"));
    up_->setText(tr("&Up"));
    down_->setText(tr("Do&wn"));
    editor_group_->setTitle(tr("Exercise"));
    validation_group_->setTitle(tr("Whole session"));
    apply_fix_->setText(tr("Apply suggested &fix"));
    use_for_run_->setText(tr("Use t&his plan for the run"));
    // A template that cannot be read says so in the new language; the choice in the box stays.
    const int chosen_template = templates_->currentIndex();
    find_templates();
    templates_->setCurrentIndex(chosen_template);
    model_->retranslate();
    retranslate_margins();
    const std::shared_ptr<const PlanCheck>& check = checker_->latest();
    if (check && check->expanded()) {
        show_check_on_timeline(*check);
    } else if (check) {
        request_check();  // why it cannot be expanded is worded by the check itself
    }
    status_words_.reword();
    details_words_.reword();
}

QWidget* ComposerScreen::build_file_bar() {
    auto* bar = new QWidget(this);
    title_ = new QLabel(bar);
    title_->setStyleSheet(QStringLiteral("font-size: 14pt; font-weight: bold;"));
    templates_ = new QComboBox(bar);
    start_from_template_ = new QPushButton(bar);
    new_empty_plan_ = new QPushButton(bar);
    open_file_ = new QPushButton(bar);
    save_file_ = new QPushButton(bar);
    stored_plans_ = new QComboBox(bar);
    open_stored_ = new QPushButton(bar);
    save_stored_ = new QPushButton(bar);
    undo_button_ = new QPushButton(bar);
    redo_button_ = new QPushButton(bar);
    auto* start = start_from_template_;
    auto* blank = new_empty_plan_;
    auto* open = open_file_;
    auto* save = save_file_;
    auto* open_stored = open_stored_;
    auto* save_stored = save_stored_;
    auto* undo = undo_button_;
    auto* redo = redo_button_;
    bind_keys(*start, KeyAction::kStartFromTemplate);
    bind_keys(*blank, KeyAction::kNewEmptyPlan);
    bind_keys(*open, KeyAction::kOpenPlanFile);
    bind_keys(*save, KeyAction::kSavePlanFile);
    bind_keys(*open_stored, KeyAction::kOpenPatientPlan);
    bind_keys(*save_stored, KeyAction::kSavePlanForPatient);
    bind_keys(*undo, KeyAction::kUndo);
    bind_keys(*redo, KeyAction::kRedo);

    // The buttons wrap onto a second line rather than widen the window past 1280 px (in Spanish they do).
    // Each group wraps as a whole: templates and files, the patient's plans, undo and redo.
    auto* buttons = new QWidget(bar);
    auto* flow = new FlowLayout(buttons, 12);
    for (const std::initializer_list<QWidget*> group :
         {std::initializer_list<QWidget*>{templates_, start, blank, open, save},
          std::initializer_list<QWidget*>{stored_plans_, open_stored, save_stored},
          std::initializer_list<QWidget*>{undo, redo}}) {
        auto* box = new QWidget(buttons);
        auto* row = new QHBoxLayout(box);
        row->setContentsMargins(0, 0, 0, 0);
        for (QWidget* widget : group) {
            widget->setParent(box);
            row->addWidget(widget);
        }
        flow->addWidget(box);
    }
    // Template names are long: the box shows their start, the list they open shows them whole.
    templates_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    templates_->setMinimumContentsLength(22);
    stored_plans_->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    stored_plans_->setMinimumContentsLength(16);
    title_->setWordWrap(true);  // a long plan name takes two lines beside the wrapped buttons
    auto* layout = new QHBoxLayout(bar);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(title_, 1);
    layout->addWidget(buttons, 3);

    auto report = [this](const QString& problem) {
        if (!problem.isEmpty()) {
            status_words_.show(fixed_wording(problem));  // worded by the step that failed
        }
    };
    // Each way to another plan first settles the edits of this one (saved, discarded, or kept by Cancel).
    connect(start, &QPushButton::clicked, this, [this, report] {
        if (unsaved_edits_settled()) {
            report(start_from_template(templates_->currentIndex()));
        }
    });
    connect(blank, &QPushButton::clicked, this, [this] {
        if (unsaved_edits_settled()) {
            document_.start_empty(tr("New empty plan"));
            select_row(-1);
        }
    });
    connect(open, &QPushButton::clicked, this, [this, report] {
        if (!dialog_may_open()) {
            status_words_.show(no_dialog_now_text);
            return;
        }
        if (!unsaved_edits_settled()) {
            return;
        }
        const QString path =
            QFileDialog::getOpenFileName(this, tr("Open plan"), QString(), tr("Plans (*.json)"));
        if (!path.isEmpty()) {
            report(open_plan_file(path));
        }
    });
    connect(save, &QPushButton::clicked, this, [this, report] { report(choose_file_and_save()); });
    connect(open_stored, &QPushButton::clicked, this, [this, report] {
        if (stored_plans_->currentIndex() < 0) {
            return;
        }
        // Chosen before the question: saving for the patient reloads the list.
        const std::int64_t chosen = stored_plans_->currentData().toLongLong();
        if (unsaved_edits_settled()) {
            report(open_stored_plan(chosen));
        }
    });
    connect(save_stored, &QPushButton::clicked, this, [this, report] { report(save_to_database()); });
    connect(undo, &QPushButton::clicked, &document_, &clinic::PlanDocument::undo);
    connect(redo, &QPushButton::clicked, &document_, &clinic::PlanDocument::redo);
    return bar;
}

QWidget* ComposerScreen::build_plan_settings() {
    auto* box = new QWidget(this);
    name_ = new QLineEdit(box);
    rate_ = new QDoubleSpinBox(box);
    rate_->setRange(sessions::kMinRateHz, sessions::kMaxRateHz);
    rate_->setDecimals(0);
    rate_->setSuffix(QStringLiteral(" Hz"));
    rate_->setKeyboardTracking(false);
    transition_speed_ = new QDoubleSpinBox(box);
    transition_speed_->setRange(0.5, 60.0);
    transition_speed_->setSuffix(QStringLiteral("°/s"));
    transition_speed_->setKeyboardTracking(false);
    warm_up_ = new QCheckBox(box);
    warm_up_repetitions_ = new QSpinBox(box);
    warm_up_repetitions_->setRange(1, 50);
    warm_up_fraction_ = new QDoubleSpinBox(box);
    warm_up_fraction_->setRange(5.0, 100.0);
    warm_up_fraction_->setDecimals(0);
    warm_up_fraction_->setKeyboardTracking(false);

    auto* layout = new QHBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    plan_name_label_ = new QLabel(box);
    rate_label_ = new QLabel(box);
    glide_label_ = new QLabel(box);
    layout->addWidget(plan_name_label_);
    layout->addWidget(name_, 2);
    layout->addWidget(rate_label_);
    layout->addWidget(rate_);
    layout->addWidget(glide_label_);
    layout->addWidget(transition_speed_);
    layout->addWidget(warm_up_);
    layout->addWidget(warm_up_repetitions_);
    layout->addWidget(warm_up_fraction_);
    layout->addStretch(1);

    connect(name_, &QLineEdit::editingFinished, this, [this] { edit_plan_settings(QStringLiteral("name")); });
    connect(rate_, &QDoubleSpinBox::valueChanged, this,
            [this] { edit_plan_settings(QStringLiteral("rate_hz")); });
    connect(transition_speed_, &QDoubleSpinBox::valueChanged, this,
            [this] { edit_plan_settings(QStringLiteral("transition_speed_deg_s")); });
    connect(warm_up_, &QCheckBox::toggled, this, [this] { edit_plan_settings(QStringLiteral("warm_up")); });
    connect(warm_up_repetitions_, &QSpinBox::valueChanged, this,
            [this] { edit_plan_settings(QStringLiteral("warm_up")); });
    connect(warm_up_fraction_, &QDoubleSpinBox::valueChanged, this,
            [this] { edit_plan_settings(QStringLiteral("warm_up")); });
    return box;
}

QWidget* ComposerScreen::build_exercise_list() {
    exercises_group_ = new QGroupBox(this);
    auto* group = exercises_group_;
    list_ = new QListView(group);
    list_->setModel(model_);
    list_->setSelectionMode(QAbstractItemView::SingleSelection);
    list_->setWordWrap(true);
    add_ = new QPushButton(group);
    duplicate_ = new QPushButton(group);
    remove_ = new QPushButton(group);
    up_ = new QPushButton(group);
    down_ = new QPushButton(group);
    // On two lines rather than widen the list past what its summaries need.
    auto* buttons = new QWidget(group);
    auto* flow = new FlowLayout(buttons);
    for (QPushButton* button : {add_, duplicate_, remove_, up_, down_}) {
        flow->addWidget(button);
    }
    bind_keys(*add_, KeyAction::kAddExercise);
    bind_keys(*duplicate_, KeyAction::kDuplicateExercise);
    bind_keys(*remove_, KeyAction::kRemoveExercise);
    bind_keys(*up_, KeyAction::kMoveExerciseUp);
    bind_keys(*down_, KeyAction::kMoveExerciseDown);
    auto* layout = new QVBoxLayout(group);
    layout->addWidget(list_, 1);
    layout->addWidget(buttons);
    connect(add_, &QPushButton::clicked, this, &ComposerScreen::add_exercise);
    connect(duplicate_, &QPushButton::clicked, this, &ComposerScreen::duplicate_exercise);
    connect(remove_, &QPushButton::clicked, this, &ComposerScreen::remove_exercise);
    connect(up_, &QPushButton::clicked, this, [this] { move_exercise(-1); });
    connect(down_, &QPushButton::clicked, this, [this] { move_exercise(+1); });
    connect(list_->selectionModel(), &QItemSelectionModel::currentRowChanged, this, [this] {
        show_current_exercise();
        update_buttons();
    });
    return group;
}

QWidget* ComposerScreen::build_validation_panel() {
    validation_group_ = new QGroupBox(this);
    auto* group = validation_group_;
    status_ = new QLabel(group);
    status_words_ = WordedLabel(status_);
    status_->setWordWrap(true);
    timeline_ = new SessionTimeline(group);
    details_ = new QLabel(group);
    details_words_ = WordedLabel(details_);
    details_->setWordWrap(true);
    details_->setTextFormat(Qt::RichText);
    details_->setAlignment(Qt::AlignTop | Qt::AlignLeft);
    details_->setTextInteractionFlags(Qt::LinksAccessibleByMouse | Qt::LinksAccessibleByKeyboard);
    connect(details_, &QLabel::linkActivated, this, [this] {
        engineering_shown_ = !engineering_shown_;
        details_words_.reword();
    });
    apply_fix_ = new QPushButton(group);
    apply_fix_->setEnabled(false);
    use_for_run_ = new QPushButton(group);
    use_for_run_->setEnabled(false);
    bind_keys(*apply_fix_, KeyAction::kApplySuggestedFix);
    bind_keys(*use_for_run_, KeyAction::kUsePlanForRun);
    auto* buttons = new QHBoxLayout();
    buttons->addWidget(apply_fix_);
    buttons->addStretch();
    buttons->addWidget(use_for_run_);
    auto* layout = new QVBoxLayout(group);
    layout->addWidget(status_);
    layout->addWidget(timeline_);
    // A long finding scrolls in its place instead of running under the buttons.
    auto* details_scroll = new VerticalScrollArea(group, 70);
    details_scroll->setWidget(details_);
    layout->addWidget(details_scroll, 1);
    layout->addLayout(buttons);
    connect(apply_fix_, &QPushButton::clicked, this, &ComposerScreen::apply_selected_suggestion);
    connect(use_for_run_, &QPushButton::clicked, this, [this] {
        clinic_.set_run_plan(model_->plan(), std::nullopt);
        status_words_.show([] { return tr("This plan is now the one the Run screen will play."); });
    });
    return group;
}

const sessions::SessionPlan& ComposerScreen::plan() const {
    return model_->plan();
}

int ComposerScreen::current_row() const {
    const QModelIndex index = list_->currentIndex();
    return index.isValid() ? index.row() : -1;
}

void ComposerScreen::select_row(int row) {
    if (row >= 0 && row < model_->exercise_count()) {
        list_->setCurrentIndex(model_->index(row));
    } else {
        list_->setCurrentIndex({});
    }
}

bool ComposerScreen::plan_is_valid() const {
    return checker_->newest_is_valid();
}

void ComposerScreen::find_templates() {
    templates_->clear();
    templates_found_ = clinic::find_plan_templates();
    for (const clinic::PlanTemplate& found : templates_found_) {
        if (found.plan) {
            templates_->addItem(QString::fromStdString(found.plan->name));
            templates_->setItemData(templates_->count() - 1, QString::fromStdString(found.plan->source),
                                    Qt::ToolTipRole);
        } else {
            // A broken template is reported rather than hidden, but it does not stop the others.
            templates_->addItem(tr("%1 (cannot be read)").arg(QFileInfo(found.file).fileName()));
            templates_->setItemData(templates_->count() - 1, found.problem, Qt::ToolTipRole);
        }
    }
}

QStringList ComposerScreen::template_files() const {
    QStringList files;
    for (const clinic::PlanTemplate& found : templates_found_) {
        files.append(found.file);
    }
    return files;
}

void ComposerScreen::reload_stored_plans() {
    stored_plans_->clear();
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    stored_plans_->setEnabled(patient.has_value());
    if (!patient || clinic_.store() == nullptr) {
        return;
    }
    try {
        for (const sessions::StoredPlan& stored : clinic_.store()->plans(patient->id)) {
            stored_plans_->addItem(QStringLiteral("%1 (%2)").arg(QString::fromStdString(stored.name),
                                                                 QString::fromStdString(stored.created_at)),
                                   QVariant::fromValue<qlonglong>(stored.id));
        }
    } catch (const std::exception& error) {
        status_words_.show([why = QString::fromStdString(error.what())] {
            return tr("The patient's plans cannot be read: %1").arg(why);
        });
    }
}

void ComposerScreen::show_undo_state() {
    undo_button_->setEnabled(document_.can_undo());
    redo_button_->setEnabled(document_.can_redo());
    undo_button_->setToolTip(document_.undo_text());
    redo_button_->setToolTip(document_.redo_text());
}

QString ComposerScreen::start_from_template(int template_index) {
    if (template_index < 0 || template_index >= static_cast<int>(templates_found_.size())) {
        return tr("Choose a template first.");
    }
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    const QString problem =
        document_.start_from_template(templates_found_[static_cast<std::size_t>(template_index)],
                                      patient ? std::optional<std::string>(patient->code) : std::nullopt);
    if (problem.isEmpty()) {
        select_row(document_.exercise_count() > 0 ? 0 : -1);
    }
    return problem;
}

QString ComposerScreen::open_plan_file(const QString& path) {
    const QString problem = document_.open_file(path);
    if (problem.isEmpty()) {
        select_row(document_.exercise_count() > 0 ? 0 : -1);
        update_title();
    }
    return problem;
}

QString ComposerScreen::save_plan_file(const QString& path) {
    const QString problem = document_.save_file(path);
    if (problem.isEmpty()) {
        update_title();
        status_words_.show([saved = document_.file_path()] { return tr("Saved to %1.").arg(saved); });
    }
    return problem;
}

QString ComposerScreen::save_to_database() {
    const std::optional<sessions::Patient>& patient = clinic_.patient();
    if (!patient || clinic_.store() == nullptr) {
        return tr("Choose a patient on the Patients screen first.");
    }
    const std::variant<sessions::StoredPlan, QString> saved =
        document_.save_to_store(*clinic_.store(), *patient);
    if (const auto* problem = std::get_if<QString>(&saved)) {
        return *problem;
    }
    reload_stored_plans();
    stored_plans_->setCurrentIndex(
        stored_plans_->findData(QVariant::fromValue<qlonglong>(std::get<sessions::StoredPlan>(saved).id)));
    status_words_.show(
        [code = QString::fromStdString(patient->code)] { return tr("Saved for %1.").arg(code); });
    return {};
}

QString ComposerScreen::choose_file_and_save() {
    if (!dialog_may_open()) {
        return no_dialog_now_text();
    }
    const QString path =
        QFileDialog::getSaveFileName(this, tr("Save plan"), document_.file_path(), tr("Plans (*.json)"));
    if (path.isEmpty()) {
        return tr("The plan was not saved.");
    }
    return save_plan_file(path);
}

QString ComposerScreen::save_where_it_belongs() {
    if (!document_.file_path().isEmpty()) {
        return save_plan_file(document_.file_path());
    }
    if (clinic_.patient() && clinic_.store() != nullptr) {
        return save_to_database();
    }
    return choose_file_and_save();
}

bool ComposerScreen::unsaved_edits_settled() {
    if (document_.is_clean()) {
        return true;
    }
    if (!dialog_may_open()) {
        status_words_.show(no_dialog_now_text);  // the plan and its edits stay as they are
        return false;
    }
    QMessageBox question(
        QMessageBox::Warning, tr("Unsaved changes"),
        tr("The plan “%1” has changes that are not saved.").arg(QString::fromStdString(model_->plan().name)),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    question.setInformativeText(tr("Save them before the plan is replaced?"));
    // Worded here: Qt's own words for these buttons come with translations the console does not ship.
    question.button(QMessageBox::Save)->setText(tr("&Save"));
    question.button(QMessageBox::Discard)->setText(tr("&Discard"));
    question.button(QMessageBox::Cancel)->setText(tr("&Cancel"));
    question.setDefaultButton(QMessageBox::Save);
    question.setEscapeButton(QMessageBox::Cancel);
    question.setObjectName(QStringLiteral("unsaved_changes_question"));
    switch (question.exec()) {
        case QMessageBox::Save: {
            const QString problem = save_where_it_belongs();
            if (!problem.isEmpty()) {
                status_words_.show(fixed_wording(problem));
            }
            return problem.isEmpty();  // a save that did not happen keeps the plan on screen
        }
        case QMessageBox::Discard:
            return true;
        default:
            return false;
    }
}

QString ComposerScreen::open_stored_plan(std::int64_t plan_id) {
    if (clinic_.store() == nullptr) {
        return tr("No database is open.");
    }
    const QString problem = document_.open_stored(*clinic_.store(), plan_id);
    if (problem.isEmpty()) {
        select_row(document_.exercise_count() > 0 ? 0 : -1);
    }
    return problem;
}

void ComposerScreen::show_plan_settings() {
    loading_settings_ = true;
    const sessions::SessionPlan& plan = model_->plan();
    name_->setText(QString::fromStdString(plan.name));
    rate_->setValue(plan.rate_hz);
    transition_speed_->setValue(plan.transition_speed_deg_s);
    warm_up_->setChecked(plan.warm_up.has_value());
    warm_up_repetitions_->setEnabled(plan.warm_up.has_value());
    warm_up_fraction_->setEnabled(plan.warm_up.has_value());
    const sessions::WarmUp warm_up = plan.warm_up.value_or(sessions::WarmUp{});
    warm_up_repetitions_->setValue(warm_up.repetitions);
    warm_up_fraction_->setValue(warm_up.range_fraction * 100.0);
    loading_settings_ = false;
    update_title();
}

void ComposerScreen::edit_plan_settings(const QString& field) {
    if (loading_settings_) {
        return;
    }
    sessions::SessionPlan plan = model_->plan();
    plan.name = name_->text().trimmed().toStdString();
    plan.rate_hz = rate_->value();
    plan.transition_speed_deg_s = transition_speed_->value();
    if (warm_up_->isChecked()) {
        plan.warm_up = sessions::WarmUp{warm_up_repetitions_->value(), warm_up_fraction_->value() / 100.0};
    } else {
        plan.warm_up.reset();
    }
    if (plan.name == model_->plan().name && field == QStringLiteral("name")) {
        return;
    }
    const int row = current_row();
    document_.replace_plan(plan, tr("Change %1").arg(field));
    select_row(row);
}

void ComposerScreen::add_exercise() {
    const int row = current_row() >= 0 ? current_row() + 1 : model_->exercise_count();
    document_.insert_exercise(row, default_exercise(), tr("Add exercise"));
    select_row(row);
}

void ComposerScreen::duplicate_exercise() {
    const int row = current_row();
    if (row < 0) {
        return;
    }
    document_.insert_exercise(row + 1, document_.exercise(row), tr("Duplicate exercise %1").arg(row + 1));
    select_row(row + 1);
}

void ComposerScreen::remove_exercise() {
    const int row = current_row();
    if (row < 0) {
        return;
    }
    document_.remove_exercise(row, tr("Remove exercise %1").arg(row + 1));
    select_row(std::min(row, model_->exercise_count() - 1));
}

void ComposerScreen::move_exercise(int delta) {
    const int row = current_row();
    const int target = row + delta;
    if (row < 0 || target < 0 || target >= model_->exercise_count()) {
        return;
    }
    document_.move_exercise(row, target, tr("Move exercise %1 to %2").arg(row + 1).arg(target + 1));
    select_row(target);
}

void ComposerScreen::show_current_exercise() {
    const int row = current_row();
    editor_->setEnabled(row >= 0);
    if (row >= 0) {
        editor_->set_exercise(model_->exercise(row));
    }
}

void ComposerScreen::request_check() {
    sessions::ValidationOptions options;
    options.patient_range = clinic_.patient_range();
    options.ankle_axis_height_m = clinic_.patient_ankle_axis_height_m();
    checker_->check(model_->plan(), clinic_.profile(), clinic_.planning_side(), options);
}

void ComposerScreen::show_check(const std::shared_ptr<const PlanCheck>& check) {
    selected_violation_ = -1;
    details_words_.clear();
    apply_fix_->setEnabled(false);
    chart_->set_stroke_limits(clinic_.profile().stroke_min_m, clinic_.profile().stroke_max_m);
    if (!check->expanded()) {
        status_words_.show(fixed_wording(
            QStringLiteral("<span style='color:#b00020'>%1</span>").arg(check->error.toHtmlEscaped())));
        stretches_.clear();
        timeline_->set_session(0.0, {}, {});
        chart_->clear_traces();
        force_chart_->clear_trace();
        ankle_shift_chart_->clear_trace();
        // Nothing to preview: the old plan's poses would be shown as this one's, and Play would play them.
        playback_->set_samples({});
        update_buttons();
        emit plan_checked(false);
        return;
    }
    show_check_on_timeline(*check);
    chart_->set_commanded(check->time_s, check->lengths_m);
    show_margins(*check);
    const double position = playback_->position_s();
    try {
        playback_->set_samples(check->poses);
        playback_->seek(std::min(position, playback_->duration_s()));
    } catch (const std::exception& error) {
        status_words_.show([why = QString::fromStdString(error.what())] {
            return tr("The 3D view cannot play this plan: %1").arg(why);
        });
    }
    status_words_.show([check, stretch_count = static_cast<int>(stretches_.size())] {
        const QString summary = tr("%1 long, %2 poses checked in %3 ms.")
                                    .arg(clock_text(check->duration_s))
                                    .arg(check->report.samples_checked)
                                    .arg(check->elapsed_ms, 0, 'f', 0);
        if (check->report.valid()) {
            return QStringLiteral("<span style='color:#1b5e20'><b>%1</b></span> %2")
                .arg(tr("Every pose is valid.").toHtmlEscaped(), summary.toHtmlEscaped());
        }
        return QStringLiteral("<span style='color:#b00020'><b>%1</b></span> %2")
            .arg(
                tr("%n invalid stretch(es): click a red band to see why.", "", stretch_count).toHtmlEscaped(),
                summary.toHtmlEscaped());
    });
    // The findings change under the user, the selection does not: the exercise being edited stays the one
    // edited, and a violation is gone to only when it is clicked.
    timeline_->set_selected_violation(-1);
    update_buttons();
    emit plan_checked(check->report.valid());
}

void ComposerScreen::show_check_on_timeline(const PlanCheck& check) {
    QVector<TimelineExercise> exercises;
    for (const sessions::ExerciseSpan& span : check.exercise_spans) {
        const auto index = static_cast<std::size_t>(span.exercise_index);
        const QString label = index < model_->plan().exercises.size()
                                  ? movement_label(model_->plan().exercises[index].movement)
                                  : QString();
        exercises.append(
            {QStringLiteral("%1. %2").arg(span.exercise_index + 1).arg(label), span.start_s, span.end_s});
    }
    // One band per stretch of the plan, whatever number of limits it breaks; its tooltip names them all.
    stretches_ = clinic::violation_stretches(check.report.violations);
    QVector<TimelineViolation> violations;
    for (const clinic::ViolationStretch& stretch : stretches_) {
        QStringList causes;
        for (const std::size_t cause : stretch.causes) {
            const sessions::Violation& violation = check.report.violations[cause];
            causes << QStringLiteral("%1: %2").arg(limit_label(violation.limit),
                                                   violation_sentence(violation));
        }
        violations.append({stretch.start_s, stretch.end_s, causes.join(QLatin1Char('\n'))});
    }
    // The same duration and bands: the selected band and the playback cursor stay where they are.
    timeline_->set_session(check.duration_s, exercises, violations);
}

void ComposerScreen::retranslate_margins() {
    chart_tabs_->setTabText(chart_tabs_->indexOf(chart_), tr("Leg lengths"));
    chart_tabs_->setTabText(chart_tabs_->indexOf(force_chart_), tr("Actuator force"));
    chart_tabs_->setTabText(chart_tabs_->indexOf(ankle_shift_chart_), tr("Ankle shift"));
    force_chart_->set_names(tr("hardest-working actuator"), tr("actuators' rating"), tr("over the rating"),
                            tr("force (N)"));
    force_chart_->setToolTip(
        tr("The force the most loaded actuator needs to move and hold the foot at each moment of the session "
           "(the foot's and the platform's weight, and the ankle resisting the movement), against what the "
           "actuators are rated for."));
    ankle_shift_chart_->set_names(tr("ankle carried off its axis"), tr("most the strap and shank take"),
                                  tr("beyond it"), tr("shift (cm)"));
    ankle_shift_chart_->setToolTip(
        tr("The platform turns about a point below the foot, the ankle about its own axis above the plate: "
           "the strapped foot is carried this far from where the ankle's axis is at rest."));
}

void ComposerScreen::show_margins(const PlanCheck& check) {
    const auto stretches_of = [&check](sessions::Limit limit) {
        std::vector<std::pair<double, double>> stretches;
        for (const sessions::Violation& violation : check.report.violations) {
            if (violation.limit == limit) {
                stretches.emplace_back(violation.start_s, violation.end_s);
            }
        }
        return stretches;
    };
    const kinematics::Mechanism& mechanism = clinic_.mechanism();
    force_chart_->set_bound(mechanism.max_actuator_force_n);
    force_chart_->set_trace(check.time_s, check.worst_leg_force_n);
    force_chart_->set_over_bound_stretches(stretches_of(sessions::Limit::kActuatorForce));
    std::vector<double> shift_cm(check.ankle_shift_m.size());
    std::transform(check.ankle_shift_m.begin(), check.ankle_shift_m.end(), shift_cm.begin(),
                   [](double metres) { return metres * 100.0; });
    const std::optional<double> bound_m = mechanism.ankle_shift_max_m;
    ankle_shift_chart_->set_bound(bound_m ? std::optional<double>(*bound_m * 100.0) : std::nullopt);
    ankle_shift_chart_->set_trace(check.time_s, shift_cm);
    ankle_shift_chart_->set_over_bound_stretches(stretches_of(sessions::Limit::kAnkleShift));
}

const sessions::Violation* ComposerScreen::cause_to_fix() const {
    const std::shared_ptr<const PlanCheck>& check = checker_->latest();
    if (!check || selected_violation_ < 0 || selected_violation_ >= static_cast<int>(stretches_.size())) {
        return nullptr;
    }
    // The first cause that one setting removes: the others may go with it, and are checked again anyway.
    for (const std::size_t cause : stretches_[static_cast<std::size_t>(selected_violation_)].causes) {
        if (check->report.violations[cause].suggestion) {
            return &check->report.violations[cause];
        }
    }
    return nullptr;
}

void ComposerScreen::select_violation(int index) {
    const std::shared_ptr<const PlanCheck>& check = checker_->latest();
    if (!check || index < 0 || index >= static_cast<int>(stretches_.size())) {
        return;
    }
    selected_violation_ = index;
    timeline_->set_selected_violation(index);
    const clinic::ViolationStretch& stretch = stretches_[static_cast<std::size_t>(index)];
    details_words_.show([this, check, causes = stretch.causes] {
        QStringList paragraphs;
        for (const std::size_t cause : causes) {
            paragraphs << talus::ui::violation_details(check->report.violations[cause], engineering_shown_);
        }
        // The engineer's numbers stay behind a link: the clinician reads the words above.
        paragraphs << QStringLiteral("<a href=\"details\">%1</a>")
                          .arg((engineering_shown_ ? tr("Hide details") : tr("Details")).toHtmlEscaped());
        QString heading;
        if (causes.size() > 1) {
            heading = QStringLiteral("<b>%1</b><br><br>")
                          .arg(tr("%n limit(s) broken at once here:", "", static_cast<int>(causes.size()))
                                   .toHtmlEscaped());
        }
        return heading + paragraphs.join(QStringLiteral("<br><br>"));
    });
    apply_fix_->setEnabled(cause_to_fix() != nullptr && check->generation == checker_->newest_generation());
    playback_->seek(stretch.start_s);
    select_row(check->report.violations[stretch.causes.front()].exercise_index);
}

void ComposerScreen::apply_selected_suggestion() {
    const sessions::Violation* fixable = cause_to_fix();
    if (fixable == nullptr) {
        return;
    }
    const sessions::Suggestion suggestion = *fixable->suggestion;  // a copy: the edit starts a new check
    try {
        const int row = current_row();
        const sessions::SessionPlan fixed = sessions::apply_suggestion(model_->plan(), suggestion);
        document_.replace_plan(fixed, tr("Apply fix: %1").arg(suggestion_in_words(suggestion)));
        select_row(row);
    } catch (const std::exception& error) {
        details_words_.show([why = QString::fromStdString(error.what())] {
            return tr("The suggested fix cannot be applied: %1").arg(why);
        });
    }
}

void ComposerScreen::update_buttons() {
    const int row = current_row();
    duplicate_->setEnabled(row >= 0);
    remove_->setEnabled(row >= 0);
    up_->setEnabled(row > 0);
    down_->setEnabled(row >= 0 && row + 1 < model_->exercise_count());
    use_for_run_->setEnabled(plan_is_valid());
}

void ComposerScreen::update_title() {
    const QString name = QString::fromStdString(model_->plan().name);
    title_->setText(document_.is_clean() ? name : name + QStringLiteral(" *"));
    title_->setToolTip(document_.file_path());
}

}  // namespace talus::ui
