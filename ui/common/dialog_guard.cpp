#include "common/dialog_guard.hpp"

#include <QCoreApplication>

#include "talus/clinic/run_service.hpp"

namespace talus::ui {

namespace {
const clinic::RunService* guarded = nullptr;
}

DialogGuard::DialogGuard(const clinic::RunService& runs) {
    guarded = &runs;
}

DialogGuard::~DialogGuard() {
    guarded = nullptr;
}

bool dialog_may_open() {
    return guarded == nullptr || !guarded->device_active();
}

QString no_dialog_now_text() {
    return QCoreApplication::translate(
        "talus::ui::DialogGuard",
        "Not while the device can move: that window would wait for an answer and block the on-screen "
        "EMERGENCY STOP. Do it once the run or the homing move has ended.");
}

}  // namespace talus::ui
