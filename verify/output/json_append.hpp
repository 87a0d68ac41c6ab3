#pragma once
// Appending to a JSON array member without the crash nlohmann::json has under an allocation
// failure: it turns a null value into an array (or object) by setting the type before
// allocating, so a failed allocation there leaves a typed value without storage, which its
// destructor then dereferences. Here the array is made whole before it enters the object, and
// the object's own insertion and the array's push_back keep the value unchanged when they fail:
// the bad_alloc reaches the command's exit 6.
#include <string>

#include <nlohmann/json.hpp>

namespace slosh::verify {

/// Appends `value` to the array `key` of the object `j`, creating the member on first use (so an
/// array with nothing appended is absent, as before).
inline void json_append(nlohmann::ordered_json& j, const std::string& key,
                        nlohmann::ordered_json value) {
    if (const auto it = j.find(key); it != j.end()) {
        it->push_back(std::move(value));
        return;
    }
    nlohmann::ordered_json array = nlohmann::ordered_json::array();
    array.push_back(std::move(value));
    j[key] = std::move(array);
}

} // namespace slosh::verify
