#pragma once
// The protocol templates a plan can start from: the JSON plans compiled into the program under
// ":/protocols" (resources/protocols/), or any folder of them.
#include <optional>
#include <vector>

#include <QString>

#include "talus/sessions/session_plan.hpp"

namespace talus::clinic {

struct PlanTemplate {
    QString file;
    /// The template's plan; empty when the file cannot be read or parsed.
    std::optional<sessions::SessionPlan> plan;
    /// Why it cannot be used (naming the file and the field); empty when it can.
    QString problem;
};

inline const QString kShippedTemplates = QStringLiteral(":/protocols");

/// Every *.json file of `folder` by name; a broken template is listed with its problem, not hidden, and does
/// not keep the others out.
std::vector<PlanTemplate> find_plan_templates(const QString& folder = kShippedTemplates);

}  // namespace talus::clinic
