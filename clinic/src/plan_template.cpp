#include "talus/clinic/plan_template.hpp"

#include <exception>

#include <QDir>

#include "plan_file.hpp"
#include "talus/sessions/plan_json.hpp"

namespace talus::clinic {

std::vector<PlanTemplate> find_plan_templates(const QString& folder) {
    std::vector<PlanTemplate> found;
    const QDir directory(folder);
    for (const QString& name : directory.entryList({QStringLiteral("*.json")}, QDir::Files, QDir::Name)) {
        PlanTemplate entry;
        entry.file = directory.filePath(name);
        QString text;
        entry.problem = read_plan_file(entry.file, text);
        if (entry.problem.isEmpty()) {
            try {
                entry.plan = sessions::parse_plan(text.toStdString());
            } catch (const std::exception& error) {
                entry.problem = QString::fromStdString(error.what());
            }
        }
        found.push_back(std::move(entry));
    }
    return found;
}

}  // namespace talus::clinic
