#include "support/ui_test_support.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <tuple>

#include <QAbstractButton>
#include <QApplication>
#include <QMessageBox>
#include <QTimer>
#include <QtTest>

#include "settings/profile_source.hpp"

namespace talus::ui::test {

bool show_active(QWidget& window) {
    window.show();
    if (!QTest::qWaitForWindowExposed(&window)) {
        return false;
    }
    window.activateWindow();
    window.raise();
    return QTest::qWaitForWindowActive(&window);
}

void answer_next_question(int button, int& asked) {
    auto* poll = new QTimer(qApp);
    poll->setInterval(5);
    QObject::connect(poll, &QTimer::timeout, [poll, button, &asked] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            poll->stop();
            poll->deleteLater();
            ++asked;
            box->button(static_cast<QMessageBox::StandardButton>(button))->click();
        }
    });
    poll->start();
}

bool expect_3d() {
    const char* value = std::getenv("TALUS_EXPECT_3D");
    if (value == nullptr || (std::strcmp(value, "0") != 0 && std::strcmp(value, "1") != 0)) {
        throw std::runtime_error("set TALUS_EXPECT_3D=1 (under Xvfb) or 0 (no display) to run the UI suites");
    }
    return std::strcmp(value, "1") == 0;
}

int differing_pixels(const QImage& a, const QImage& b) {
    if (a.size() != b.size()) {
        return a.width() * a.height();
    }
    const QImage x = a.convertToFormat(QImage::Format_RGB32);
    const QImage y = b.convertToFormat(QImage::Format_RGB32);
    int count = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            const int d = std::abs(qRed(p[col]) - qRed(q[col])) + std::abs(qGreen(p[col]) - qGreen(q[col])) +
                          std::abs(qBlue(p[col]) - qBlue(q[col]));
            count += d > 24 ? 1 : 0;
        }
    }
    return count;
}

int red_pixels(const QImage& image) {
    const QImage x = image.convertToFormat(QImage::Format_RGB32);
    int count = 0;
    for (int row = 0; row < x.height(); ++row) {
        const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(row));
        for (int col = 0; col < x.width(); ++col) {
            count += (qRed(p[col]) > 150 && qGreen(p[col]) < 90 && qBlue(p[col]) < 90) ? 1 : 0;
        }
    }
    return count;
}

namespace {
std::vector<Suite>& registered() {
    static std::vector<Suite> all;
    return all;
}
}  // namespace

const std::vector<Suite>& suites() {
    return registered();
}

int register_suite(const char* folder, const char* name, SuiteRunner runner) {
    std::vector<Suite>& all = registered();
    Suite suite{folder, name, std::move(runner)};
    const auto at = std::upper_bound(all.begin(), all.end(), suite, [](const Suite& a, const Suite& b) {
        return std::tie(a.folder, a.name) < std::tie(b.folder, b.name);
    });
    all.insert(at, std::move(suite));
    return static_cast<int>(all.size());
}

}  // namespace talus::ui::test
