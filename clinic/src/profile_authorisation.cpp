#include "talus/clinic/profile_authorisation.hpp"

#include <exception>
#include <string>
#include <vector>

#include "talus/kinematics/device_profile_json.hpp"

namespace talus::clinic {

std::optional<kinematics::DeviceProfile> authorised_profile(const sessions::SessionStore& store) {
    const std::vector<sessions::AuditEntry> entries = store.audit_entries();
    for (auto entry = entries.rbegin(); entry != entries.rend(); ++entry) {
        if (entry->action != kProfileAuthorisedAction || !entry->user_name) {
            continue;
        }
        try {
            return kinematics::parse_device_profile(entry->detail);
        } catch (const std::exception&) {
            continue;  // an entry no longer read as a profile authorises nothing; an older one may
        }
    }
    return std::nullopt;
}

bool record_authorised_profile(sessions::SessionStore& store, const kinematics::DeviceProfile& profile) {
    const std::optional<sessions::UserAccount>& user = store.acting_user();
    if (!user || user->role != sessions::UserRole::kAdmin || !store.audits()) {
        return false;
    }
    store.record_audit(
        {std::string(kProfileAuthorisedAction), std::nullopt, kinematics::device_profile_to_json(profile)});
    return true;
}

}  // namespace talus::clinic
