#pragma once
// Every key the console answers to, in one table: the screens give their buttons these keys (bind_keys), and
// Help -> Keyboard lists this same table, so the list cannot drift from what the keys do. A key of a button
// works while its screen is shown; the screens' own keys (Ctrl+1...) and F1 work everywhere.
#include <span>

#include <QKeySequence>
#include <QString>

class QAbstractButton;
class QWidget;

namespace talus::ui {

enum class KeyAction {
    kShowPatients,
    kShowComposer,
    kShow3dView,
    kShowRun,
    kShowReplay,
    kShowWorkspace,
    kShowSettings,
    kKeyboardHelp,
    kEmergencyStop,
    kFindPatient,
    kNewPatient,
    kSavePatient,
    kRecordAssessment,
    kStartFromTemplate,
    kNewEmptyPlan,
    kOpenPlanFile,
    kSavePlanFile,
    kOpenPatientPlan,
    kSavePlanForPatient,
    kUndo,
    kRedo,
    kAddExercise,
    kDuplicateExercise,
    kRemoveExercise,
    kMoveExerciseUp,
    kMoveExerciseDown,
    kApplySuggestedFix,
    kUsePlanForRun,
    kPlayPause,
    kOpenPlanIn3d,
    kNeutralPose,
    kCameraFront,
    kCameraSide,
    kCameraTop,
    kCameraFreeOrbit,
    kReachableEnvelope,
    kHome,
    kStart,
    kPause,
    kResume,
    kStop,
    kSlower,
    kFaster,
    kAcknowledge,
    kPain,
    kJog,
    kJogDorsiflexion,
    kJogPlantarflexion,
    kJogEversion,
    kJogInversion,
    kJogAbduction,
    kJogAdduction,
    kMarkRange,
    kExportCsv,
    kSessionReport,
    kChooseDatabase,
    kChooseProfileFile,
    kApplySettings,
};

struct KeyBinding {
    KeyAction action;
    /// Where the key works and what it does, in English: translated where shown (screen_text(), what_text()).
    const char* screen;
    const char* what;
    QKeySequence keys;
    /// A second key that does the same (Esc beside Space); empty for most.
    QKeySequence also = {};
};

/// The whole table, in the order Help -> Keyboard lists it (by screen).
std::span<const KeyBinding> key_bindings();
const KeyBinding& key_binding(KeyAction action);
/// In the current language.
QString screen_text(const KeyBinding& binding);
QString what_text(const KeyBinding& binding);
/// "Ctrl+S", as the keyboard says it on this system.
QString keys_text(const KeyBinding& binding);

/// Gives the button its keys from the table (they click it while it is shown and enabled, and give it the
/// focus), and lets it take the focus by Tab and by click.
void bind_keys(QAbstractButton& button, KeyAction action);

}  // namespace talus::ui
