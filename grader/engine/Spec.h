#pragma once
// Loading and validating grader/specs/*.json (schema in grader/README.md). Validation happens
// before anything runs; the first problem is reported as "FILE: /json/path: what is wrong".

#include <nlohmann/json.hpp>

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace dec::grader {

class SpecError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct TestSpec {
    std::string id, name, exercise, check;
    std::vector<std::string> meshes;  // as written in the spec
    nlohmann::json params = nlohmann::json::object();
    double tolerance = 1e-8;
    double points = 1.0;
    std::string visibility = "visible";
    double timeoutSeconds = 20.0;
    long memoryMegabytes = 2048;
    std::string hint;
    std::vector<std::string> tags;
};

struct AssignmentSpec {
    std::string file;
    std::string assignment;  // e.g. "ch06-laplacian"
    std::string title;
    std::vector<TestSpec> tests;
};

// Mesh names from meshes/manifest.json, resolved to paths.
class MeshCatalog {
public:
    MeshCatalog() = default;
    MeshCatalog(const std::string& root);  // reads <root>/meshes/manifest.json when present
    // The file a spec's mesh entry stands for, or "" when it names nothing that exists.
    std::string resolve(const std::string& entry) const;
    std::vector<std::string> names() const;

private:
    std::string root_;
    std::map<std::string, std::string> files_;
};

AssignmentSpec loadSpec(const std::string& path, const MeshCatalog& meshes);

}  // namespace dec::grader
