// Reading a user's JSON file strictly: one line for each way it can be wrong, naming the file, and for a syntax
// error the byte offset. Beyond what nlohmann's parser refuses (syntax, ill-formed UTF-8), this refuses what it
// would let through silently: a key written twice in one object (nlohmann keeps the last), nesting deeper than
// a configuration can mean, and a file too large to be one.
#pragma once

#include "material.hpp"  // InvalidParameter

#include <nlohmann/json.hpp>

#include <fstream>
#include <set>
#include <string>
#include <vector>

namespace soildem {

constexpr std::size_t kMaxJsonFileBytes = 1 << 20;  ///< a configuration is a few kB
constexpr int kMaxJsonDepth = 32;                    ///< the deepest configuration nests 3 levels

/// The JSON object in `path`; `what` names the file in messages ("configuration file").
inline nlohmann::json read_json_file(const std::string& path, const std::string& what = "configuration file") {
    const std::string who = what + " '" + path + "'";
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InvalidParameter("cannot open " + who);
    std::string text;
    char buf[65536];
    while (in.read(buf, sizeof buf) || in.gcount() > 0) {
        text.append(buf, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxJsonFileBytes)
            throw InvalidParameter(who + " is larger than " + std::to_string(kMaxJsonFileBytes) + " bytes: not a configuration");
    }
    struct Open {                 // an object being read: its keys so far, the one whose value is being read
        std::set<std::string> keys;
        std::string current;
    };
    std::vector<Open> open;
    const auto callback = [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using E = nlohmann::json::parse_event_t;
        if (depth > kMaxJsonDepth)
            throw InvalidParameter(who + " nests deeper than " + std::to_string(kMaxJsonDepth) + " levels: not a configuration");
        if (event == E::object_start) open.emplace_back();
        else if (event == E::object_end && !open.empty()) open.pop_back();
        else if (event == E::key && !open.empty()) {
            const std::string key = parsed.get<std::string>();
            if (!open.back().keys.insert(key).second) {
                std::string dotted;
                for (std::size_t i = 0; i + 1 < open.size(); ++i) dotted += open[i].current + ".";
                throw InvalidParameter(dotted + key + " is written twice in " + who + " (a key may appear once per object)");
            }
            open.back().current = key;
        }
        return true;
    };
    // nlohmann's message after its "[json.exception...] " tag, with any byte outside ASCII shown as '?' (the
    // message quotes what it read, which may be the ill-formed UTF-8 itself)
    const auto plain = [](const std::string& message) {
        const auto tag_end = message.find("] ");
        std::string out = tag_end == std::string::npos ? message : message.substr(tag_end + 2);
        for (char& ch : out)
            if (static_cast<unsigned char>(ch) >= 0x80 || static_cast<unsigned char>(ch) < 0x20) ch = '?';
        return out;
    };
    try {
        return nlohmann::json::parse(text, callback);
    } catch (const nlohmann::json::parse_error& e) {
        throw InvalidParameter(who + " is not valid JSON at byte " + std::to_string(e.byte) + ": " + plain(e.what()));
    } catch (const nlohmann::json::exception& e) {  // out_of_range 406: a number beyond double's range
        throw InvalidParameter(who + " is not valid JSON: " + plain(e.what()) + " (numbers must be finite doubles)");
    }
}

}  // namespace soildem
