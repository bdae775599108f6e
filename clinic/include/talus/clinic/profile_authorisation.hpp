#pragma once
// The device profile a clinic's database authorises: on a database with accounts the profile (and the
// safety limits in it) is an admin's choice, recorded in the database's own audit trail as the whole profile
// (action device_profile_authorised, detail its JSON, by that admin). Whatever database was open before, the
// profile in force on this one is that choice (clinic::Clinic holds to it when it opens the database): a
// profile made looser on a database without accounts does not come back with the clinician.
#include <optional>
#include <string_view>

#include "talus/kinematics/device_profile.hpp"
#include "talus/sessions/session_store.hpp"

namespace talus::clinic {

inline constexpr std::string_view kProfileAuthorisedAction = "device_profile_authorised";

/// The profile an admin of `store` chose last; none when no admin has chosen one (or the recorded text no
/// longer reads as a profile).
std::optional<kinematics::DeviceProfile> authorised_profile(const sessions::SessionStore& store);

/// Records `profile` as the one `store` authorises, by its acting user, who must be an admin of it: false,
/// and nothing recorded, when nobody or a therapist acts.
bool record_authorised_profile(sessions::SessionStore& store, const kinematics::DeviceProfile& profile);

}  // namespace talus::clinic
