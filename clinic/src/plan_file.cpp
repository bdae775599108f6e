#include "plan_file.hpp"

#include <QCoreApplication>
#include <QFile>

namespace talus::clinic {

QString read_plan_file(const QString& path, QString& text) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        return QCoreApplication::translate("talus::clinic::PlanDocument", "%1 cannot be read: %2")
            .arg(path, file.errorString());
    }
    text = QString::fromUtf8(file.readAll());
    return {};
}

}  // namespace talus::clinic
