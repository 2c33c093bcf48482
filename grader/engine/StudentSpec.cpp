#include "StudentSpec.h"

#include <nlohmann/json.hpp>

#include <fstream>

namespace dec::grader {

std::string visibleSpecText(const std::string& path, const MeshCatalog& meshes)
{
    loadSpec(path, meshes);  // the same validation as grading, so a broken spec is not shipped
    std::ifstream in(path);
    nlohmann::ordered_json spec = nlohmann::ordered_json::parse(in);  // keeps the keys in their order
    const nlohmann::ordered_json defaults = spec.contains("defaults") ? spec["defaults"] : nlohmann::ordered_json::object();
    const std::string fallback = defaults.value("visibility", std::string("visible"));
    nlohmann::ordered_json visible = nlohmann::ordered_json::array();
    for (const auto& test : spec["tests"])
        if (test.value("visibility", fallback) == "visible") visible.push_back(test);
    spec["tests"] = visible;
    return spec.dump(2) + "\n";
}

}  // namespace dec::grader
