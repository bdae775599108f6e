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
    for (const auto& [name, value] : object.items()) {
        args[name] = value.is_string() ? value.get<std::string>() : value.dump();
    }
    return args;
}

EventArgs event_args_from_text(std::string_view text) {
    const nlohmann::json object = nlohmann::json::parse(text, nullptr, false);
    return object.is_discarded() ? EventArgs{} : event_args_from_json(object);
}

}  // namespace talus::sessions::detail
