#include "side_option.hpp"

#include <filesystem>
#include <iostream>

#include "database_option.hpp"

namespace talus::cli {

std::optional<kinematics::FootSide> side_option(const ArgumentList& arguments) {
    const auto text = arguments.option("side");
    if (!text) {
        return std::nullopt;
    }
    const auto side = kinematics::kFootSideNames.from_name(*text);
    if (!side) {
        throw UsageError("--side must be left or right, got '" + *text + "'");
    }
    return side;
}

ChosenSide side_from_option(const ArgumentList& arguments, const std::optional<sessions::Patient>& patient) {
    if (const auto side = side_option(arguments)) {
        return {*side, "option"};
    }
    if (patient && patient->injured_side) {
        return {*patient->injured_side, "patient"};
    }
    return {kinematics::FootSide::kRight, "default"};
}

std::optional<sessions::Patient> plan_patient(const ArgumentList& arguments,
                                              const sessions::SessionPlan& plan) {
    if (!plan.patient_code || arguments.option("side")) {
        return std::nullopt;
    }
    const sessions::StoreLocation location = database_location_from_option(arguments);
    const std::filesystem::path& file = location.file();
    std::error_code error;
    if (location.is_file() && !std::filesystem::exists(file, error)) {
        if (arguments.option("db")) {
            throw UsageError("--db: there is no database at " + file.string());
        }
        return std::nullopt;
    }
    sessions::SessionStore store = open_database_as_user(arguments, std::cerr);
    const auto patient = store.patient_by_code(*plan.patient_code);
    if (patient) {
        audit_read(store, patient->code, "the plan's patient, for the foot to check it on");
    }
    return patient;
}

}  // namespace talus::cli
