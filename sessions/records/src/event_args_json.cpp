#include "event_args_json.hpp"

#include "utf8_text.hpp"

namespace talus::sessions::detail {

nlohmann::json event_args_to_json(const EventArgs& args) {
    nlohmann::json object = nlohmann::json::object();
    for (const auto& [name, value] : args) {
        object[with_replacement_characters(name)] = with_replacement_characters(value);
    }
    return object;
}

std::string event_args_to_text(const EventArgs& args) {
    return event_args_to_json(args).dump();
}

EventArgs event_args_from_json(const nlohmann::json& object) {
    EventArgs args;
    if (!object.is_object()) {
        return args;
    }
    for (const auto& item : object.items()) {
        const nlohmann::json& value = item.value();
        if (value.is_string()) {
            args[item.key()] = value.get<std::string>();
        } else if (value.is_number() || value.is_boolean()) {
            args[item.key()] = value.dump();
        }
        // An array, an object or null is no arg's value: that arg is lost, never the event. Never dumped:
        // dump() recurses, and a 100 000-deep array ran it out of stack
        // (tests/fuzz/regressions/run_recovery).
    }
    return args;
}

EventArgs event_args_from_text(std::string_view text) {
    const nlohmann::json object = nlohmann::json::parse(text, nullptr, false);
    return object.is_discarded() ? EventArgs{} : event_args_from_json(object);
}

}  // namespace talus::sessions::detail
