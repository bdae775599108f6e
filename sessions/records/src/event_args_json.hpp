#pragma once
// Internal: an event's args as the JSON object the events table and recovery files keep (every value a
// string). Reading is forgiving: what another program wrote there wrongly loses the args, never the event,
// whose English message still says what happened.
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "talus/sessions/run_event.hpp"

namespace talus::sessions::detail {

nlohmann::json event_args_to_json(const EventArgs& args);
std::string event_args_to_text(const EventArgs& args);
/// Strings are taken as they are, numbers and booleans as their JSON text, other values (arrays, objects,
/// null) left out; anything but an object: no args.
EventArgs event_args_from_json(const nlohmann::json& object);
EventArgs event_args_from_text(std::string_view text);

}  // namespace talus::sessions::detail
