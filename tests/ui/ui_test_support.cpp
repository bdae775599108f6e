#include "ui_test_support.hpp"

#include <cstdlib>
#include <cstring>
#include <map>
#include <stdexcept>

#include "talus/ui/profile_source.hpp"

namespace talus::ui::test {

bool expect_3d() {
    const char* value = std::getenv("TALUS_EXPECT_3D");
    if (value == nullptr || (std::strcmp(value, "0") != 0 && std::strcmp(value, "1") != 0)) {
        throw std::runtime_error("set TALUS_EXPECT_3D=1 (under Xvfb) or 0 (no display) to run the UI suites");
    }
    return std::strcmp(value, "1") == 0;
}

kinematics::DeviceProfile default_profile() {
    return load_profile(kBuiltinDefaultProfile);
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

std::map<std::string, SuiteRunner>& suites() {
    static std::map<std::string, SuiteRunner> registered;
    return registered;
}

int register_suite(const char* name, SuiteRunner runner) {
    suites().emplace(name, std::move(runner));
    return static_cast<int>(suites().size());
}

}  // namespace talus::ui::test
