#include "StudentSpec.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace dec::grader {
namespace {

using Json = nlohmann::ordered_json;

// `value` on one line, with a space after each comma and colon.
std::string oneLine(const Json& value)
{
    if (value.is_object()) {
        if (value.empty()) return "{}";
        std::string text = "{ ";
        bool first = true;
        for (const auto& [key, item] : value.items()) {
            text += (first ? "" : ", ") + Json(key).dump() + ": " + oneLine(item);
            first = false;
        }
        return text + " }";
    }
    if (value.is_array()) {
        std::string text = "[";
        for (std::size_t i = 0; i < value.size(); ++i) text += (i ? ", " : "") + oneLine(value[i]);
        return text + "]";
    }
    return value.dump();
}

}  // namespace

std::string visibleSpecText(const std::string& path, const MeshCatalog& meshes)
{
    loadSpec(path, meshes);  // the same validation as grading, so a broken spec is not shipped
    std::ifstream in(path);
    const Json spec = Json::parse(in);
    const Json defaults = spec.contains("defaults") ? spec["defaults"] : Json::object();
    const std::string fallback = defaults.value("visibility", std::string("visible"));
    std::string text = "{\n";
    bool firstKey = true;
    for (const auto& [key, value] : spec.items()) {
        text += std::string(firstKey ? "" : ",\n") + "  " + Json(key).dump() + ": ";
        firstKey = false;
        if (key != "tests") {
            text += oneLine(value);
            continue;
        }
        std::string tests;
        for (const Json& t : value)
            if (t.value("visibility", fallback) == "visible") tests += std::string(tests.empty() ? "" : ",\n") + "    " + oneLine(t);
        text += tests.empty() ? "[]" : "[\n" + tests + "\n  ]";
    }
    return text + "\n}\n";
}

}  // namespace dec::grader
