#include "common/key_bindings.hpp"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <QAbstractButton>
#include <QCoreApplication>
#include <QShortcut>

namespace talus::ui {

namespace {

// The context the table's words are translated in (lupdate reads QT_TRANSLATE_NOOP).
constexpr const char* kContext = "talus::ui::KeyBindings";

std::vector<KeyBinding> make_table() {
    using A = KeyAction;
    const auto key = [](const char* text) { return QKeySequence(QString::fromLatin1(text)); };
    const char* everywhere = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Every screen");
    const char* patients = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Patients");
    const char* composer = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Composer");
    const char* previews =
        QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Composer, 3D view, Replay and progress");
    const char* view = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "3D view");
    const char* every_view = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Every screen with a 3D view");
    const char* run = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Run");
    const char* replay = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Replay and progress");
    const char* settings = QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Settings");
    return {
        {A::kEmergencyStop, everywhere,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings",
                           "Emergency stop while the device can move: Esc always, Space whenever the "
                           "focus is not in a text field (there it types a space)"),
         QKeySequence(Qt::Key_Space), QKeySequence(Qt::Key_Escape)},
        {A::kShowPatients, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show Patients"),
         key("Ctrl+1")},
        {A::kShowComposer, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show Composer"),
         key("Ctrl+2")},
        {A::kShow3dView, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show 3D view"),
         key("Ctrl+3")},
        {A::kShowRun, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show Run"), key("Ctrl+4")},
        {A::kShowReplay, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show Replay and progress"),
         key("Ctrl+5")},
        {A::kShowWorkspace, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show Workspace"),
         key("Ctrl+6")},
        {A::kShowSettings, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show Settings"),
         key("Ctrl+7")},
        {A::kKeyboardHelp, everywhere, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "This list of keys"),
         QKeySequence(Qt::Key_F1)},
        {A::kFindPatient, patients, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Search the patients"),
         key("Ctrl+F")},
        {A::kNewPatient, patients, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "New patient"), key("Ctrl+N")},
        {A::kSavePatient, patients,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Save the patient (Enter in the patient's fields)"),
         key("Ctrl+S")},
        {A::kRecordAssessment, patients,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Record the assessment (Enter in its fields)"),
         key("Ctrl+R")},
        {A::kStartFromTemplate, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Start from the chosen template"), key("Ctrl+T")},
        {A::kNewEmptyPlan, composer, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "New empty plan"),
         key("Ctrl+N")},
        {A::kOpenPlanFile, composer, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Open a plan file"),
         key("Ctrl+O")},
        {A::kSavePlanFile, composer, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Save the plan to a file"),
         key("Ctrl+S")},
        {A::kOpenPatientPlan, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Open the chosen plan of the patient"),
         key("Ctrl+Shift+O")},
        {A::kSavePlanForPatient, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Save the plan for the patient"), key("Ctrl+Shift+S")},
        {A::kUndo, composer, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Undo"),
         QKeySequence(QKeySequence::Undo)},
        {A::kRedo, composer, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Redo"),
         QKeySequence(QKeySequence::Redo)},
        {A::kAddExercise, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Add an exercise after the chosen one"), key("Ctrl+E")},
        {A::kDuplicateExercise, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Duplicate the chosen exercise"), key("Ctrl+D")},
        {A::kRemoveExercise, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Remove the chosen exercise"), key("Ctrl+Del")},
        {A::kMoveExerciseUp, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Move the chosen exercise up"), key("Ctrl+Shift+Up")},
        {A::kMoveExerciseDown, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Move the chosen exercise down"),
         key("Ctrl+Shift+Down")},
        {A::kApplySuggestedFix, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Apply the suggested fix of the chosen violation"),
         key("Ctrl+Shift+F")},
        {A::kUsePlanForRun, composer,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Use this plan for the run"), key("Ctrl+Return")},
        {A::kPlayPause, previews, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Play or pause the preview"),
         key("Ctrl+P")},
        {A::kOpenPlanIn3d, view, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Open a plan file to play"),
         key("Ctrl+O")},
        {A::kNeutralPose, view, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Back to neutral"),
         key("Ctrl+0")},
        {A::kCameraFront, every_view, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Camera from the front"),
         key("Ctrl+Alt+1")},
        {A::kCameraSide, every_view, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Camera from the side"),
         key("Ctrl+Alt+2")},
        {A::kCameraTop, every_view, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Camera from above"),
         key("Ctrl+Alt+3")},
        {A::kCameraFreeOrbit, every_view,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Free orbit (drag to turn the view)"),
         key("Ctrl+Alt+4")},
        {A::kReachableEnvelope, every_view,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Show or hide the reachable envelope"),
         key("Ctrl+Alt+5")},
        {A::kHome, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Home the device"),
         QKeySequence(Qt::Key_F5)},
        {A::kStart, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Start the run"),
         QKeySequence(Qt::Key_F6)},
        {A::kPause, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Pause"), QKeySequence(Qt::Key_F7)},
        {A::kResume, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Resume"), QKeySequence(Qt::Key_F8)},
        {A::kStop, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Stop (slow down, back to neutral)"),
         QKeySequence(Qt::Key_F9)},
        {A::kSlower, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Slower: 5 % less of the plan's speed"),
         key("Ctrl+-")},
        {A::kFaster, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Faster: 5 % more, up to the plan's own speed"),
         key("Ctrl++"), key("Ctrl+=")},
        {A::kAcknowledge, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Acknowledge a stop, once the patient is checked"),
         QKeySequence(Qt::Key_F4)},
        {A::kPain, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Pain: slow to a hold and log the pose (during a run)"),
         QKeySequence(Qt::Key_F3)},
        {A::kJog, run, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Start or end a jog"),
         QKeySequence(Qt::Key_F2)},
        {A::kJogDorsiflexion, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Hold to jog toward dorsiflexion (while a jog runs)"),
         QKeySequence(Qt::Key_Up)},
        {A::kJogPlantarflexion, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Hold to jog toward plantarflexion (while a jog runs)"),
         QKeySequence(Qt::Key_Down)},
        {A::kJogEversion, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Hold to jog toward eversion (while a jog runs)"),
         QKeySequence(Qt::Key_Right)},
        {A::kJogInversion, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Hold to jog toward inversion (while a jog runs)"),
         QKeySequence(Qt::Key_Left)},
        {A::kJogAbduction, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Hold to jog toward abduction (while a jog runs)"),
         QKeySequence(Qt::Key_PageUp)},
        {A::kJogAdduction, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Hold to jog toward adduction (while a jog runs)"),
         QKeySequence(Qt::Key_PageDown)},
        {A::kMarkRange, run,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings",
                           "Mark the range where the patient says stop, in the direction last jogged"),
         key("Ctrl+M")},
        {A::kExportCsv, replay, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Export the run to CSV"),
         key("Ctrl+E")},
        {A::kSessionReport, replay, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Session report (PDF)"),
         key("Ctrl+R")},
        {A::kChooseDatabase, settings,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Choose the database file"), key("Ctrl+D")},
        {A::kChooseProfileFile, settings,
         QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Choose a device profile file"), key("Ctrl+F")},
        {A::kApplySettings, settings, QT_TRANSLATE_NOOP("talus::ui::KeyBindings", "Apply the settings"),
         key("Ctrl+S")},
    };
}

}  // namespace

std::span<const KeyBinding> key_bindings() {
    static const std::vector<KeyBinding> table = make_table();
    return table;
}

const KeyBinding& key_binding(KeyAction action) {
    const std::span<const KeyBinding> table = key_bindings();
    const auto found = std::find_if(table.begin(), table.end(),
                                    [action](const KeyBinding& row) { return row.action == action; });
    if (found == table.end()) {
        throw std::logic_error("a key action with no row in the key table");
    }
    return *found;
}

QString screen_text(const KeyBinding& binding) {
    return QCoreApplication::translate(kContext, binding.screen);
}

QString what_text(const KeyBinding& binding) {
    return QCoreApplication::translate(kContext, binding.what);
}

QString keys_text(const KeyBinding& binding) {
    QString text = binding.keys.toString(QKeySequence::NativeText);
    if (!binding.also.isEmpty()) {
        text += QStringLiteral(" / ") + binding.also.toString(QKeySequence::NativeText);
    }
    return text;
}

void bind_keys(QAbstractButton& button, KeyAction action) {
    // A shortcut of its own rather than the button's: the button's is the underlined letter of its text
    // (Alt+letter), which each language chooses. Qt answers it only while the button is shown and enabled,
    // so the same key can mean another thing on another screen, and a button that is off stays off.
    const KeyBinding& binding = key_binding(action);
    for (const QKeySequence& keys : {binding.keys, binding.also}) {
        if (keys.isEmpty()) {
            continue;
        }
        auto* shortcut = new QShortcut(keys, &button);
        shortcut->setContext(Qt::WindowShortcut);
        QObject::connect(shortcut, &QShortcut::activated, &button, [&button] {
            button.setFocus(Qt::ShortcutFocusReason);
            button.click();
        });
    }
    button.setFocusPolicy(Qt::StrongFocus);
}

}  // namespace talus::ui
