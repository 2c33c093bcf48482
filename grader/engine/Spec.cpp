#include "Spec.h"

#include <grader/Check.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sys/stat.h>

namespace dec::grader {
namespace {

bool exists(const std::string& path)
{
    struct stat s {};
    return stat(path.c_str(), &s) == 0 && S_ISREG(s.st_mode);
}

class Validator {
public:
    explicit Validator(std::string file) : file_(std::move(file)) {}
    [[noreturn]] void fail(const std::string& path, const std::string& what) const { throw SpecError(file_ + ": " + path + ": " + what); }

    const nlohmann::json& field(const nlohmann::json& object, const std::string& path, const std::string& key) const
    {
        if (!object.contains(key)) fail(path, "missing field \"" + key + "\"");
        return object.at(key);
    }
    std::string string(const nlohmann::json& v, const std::string& path) const
    {
        if (!v.is_string()) fail(path, "expected a string, found " + std::string(v.type_name()));
        return v.get<std::string>();
    }
    double number(const nlohmann::json& v, const std::string& path, double min, bool strict) const
    {
        if (!v.is_number()) fail(path, "expected a number, found " + std::string(v.type_name()));
        const double x = v.get<double>();
        if (x < min || (strict && x == min)) fail(path, "must be " + std::string(strict ? "greater than " : "at least ") + std::to_string(min));
        return x;
    }
    std::vector<std::string> strings(const nlohmann::json& v, const std::string& path) const
    {
        if (!v.is_array()) fail(path, "expected an array of strings, found " + std::string(v.type_name()));
        std::vector<std::string> out;
        for (std::size_t i = 0; i < v.size(); ++i) out.push_back(string(v[i], path + "/" + std::to_string(i)));
        return out;
    }

private:
    std::string file_;
};

bool hasType(const nlohmann::json& v, ParamType t)
{
    switch (t) {
    case ParamType::Number: return v.is_number();
    case ParamType::Integer: return v.is_number_integer();
    case ParamType::String: return v.is_string();
    case ParamType::Boolean: return v.is_boolean();
    case ParamType::Array: return v.is_array();
    case ParamType::Object: return v.is_object();
    }
    return false;
}

const char* typeName(ParamType t)
{
    switch (t) {
    case ParamType::Number: return "a number";
    case ParamType::Integer: return "an integer";
    case ParamType::String: return "a string";
    case ParamType::Boolean: return "true or false";
    case ParamType::Array: return "an array";
    case ParamType::Object: return "an object";
    }
    return "?";
}

const std::set<std::string> kTestFields = {"id", "name", "exercise", "check", "meshes", "params", "tolerance", "points",
                                           "visibility", "timeout_s", "memory_mb", "hint", "tags"};
const std::set<std::string> kDefaultFields = {"tolerance", "points", "visibility", "timeout_s", "memory_mb", "hint", "tags"};
const std::set<std::string> kVisibilities = {"visible", "hidden", "after_due_date", "after_published"};

}  // namespace

MeshCatalog::MeshCatalog(const std::string& root) : root_(root)
{
    std::ifstream in(root + "/meshes/manifest.json");
    if (!in) return;
    const nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
    if (manifest.is_discarded() || !manifest.contains("meshes") || !manifest["meshes"].is_array())
        throw SpecError(root + "/meshes/manifest.json: not a valid mesh manifest");
    for (const auto& m : manifest["meshes"])
        if (m.contains("name") && m.contains("file") && m["name"].is_string() && m["file"].is_string())
            files_[m["name"].get<std::string>()] = root + "/meshes/" + m["file"].get<std::string>();
}

std::string MeshCatalog::resolve(const std::string& entry) const
{
    auto it = files_.find(entry);
    if (it != files_.end()) return exists(it->second) ? it->second : std::string();
    if (!entry.empty() && entry[0] == '/') return exists(entry) ? entry : std::string();
    const std::string relative = root_ + "/" + entry;
    return exists(relative) ? relative : std::string();
}

std::vector<std::string> MeshCatalog::names() const
{
    std::vector<std::string> n;
    for (const auto& e : files_) n.push_back(e.first);
    return n;
}

AssignmentSpec loadSpec(const std::string& path, const MeshCatalog& meshes)
{
    std::ifstream in(path);
    if (!in) throw SpecError(path + ": cannot open the spec file");
    nlohmann::json root;
    try {
        root = nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw SpecError(path + ": not valid JSON: " + e.what());
    }
    const Validator v(path);
    if (!root.is_object()) v.fail("/", "the spec must be a JSON object");
    for (const auto& [key, value] : root.items())
        if (key != "assignment" && key != "title" && key != "defaults" && key != "tests") v.fail("/" + key, "unknown field");
    AssignmentSpec spec;
    spec.file = path;
    spec.assignment = v.string(v.field(root, "/", "assignment"), "/assignment");
    spec.title = root.contains("title") ? v.string(root["title"], "/title") : spec.assignment;
    const nlohmann::json defaults = root.contains("defaults") ? root["defaults"] : nlohmann::json::object();
    if (!defaults.is_object()) v.fail("/defaults", "expected an object");
    for (const auto& [key, value] : defaults.items())
        if (!kDefaultFields.count(key)) v.fail("/defaults/" + key, "unknown or non-defaultable field");

    const nlohmann::json& tests = v.field(root, "/", "tests");
    if (!tests.is_array()) v.fail("/tests", "expected an array of tests");
    std::set<std::string> ids;
    for (std::size_t i = 0; i < tests.size(); ++i) {
        const std::string at = "/tests/" + std::to_string(i);
        const nlohmann::json& t = tests[i];
        if (!t.is_object()) v.fail(at, "expected an object");
        for (const auto& [key, value] : t.items())
            if (!kTestFields.count(key)) v.fail(at + "/" + key, "unknown field");
        auto get = [&](const std::string& key) -> const nlohmann::json* {
            if (t.contains(key)) return &t[key];
            if (defaults.contains(key)) return &defaults[key];
            return nullptr;
        };
        auto where = [&](const std::string& key) { return t.contains(key) ? at + "/" + key : "/defaults/" + key; };

        TestSpec test;
        test.id = v.string(v.field(t, at, "id"), at + "/id");
        if (!ids.insert(test.id).second) v.fail(at + "/id", "duplicate test id \"" + test.id + "\"");
        test.name = t.contains("name") ? v.string(t["name"], at + "/name") : test.id;
        test.exercise = v.string(v.field(t, at, "exercise"), at + "/exercise");
        test.check = v.string(v.field(t, at, "check"), at + "/check");
        const CheckKind* kind = findCheck(test.check);
        if (!kind) {
            std::string known;
            for (const CheckKind* k : allChecks()) known += (known.empty() ? "" : ", ") + k->name;
            v.fail(at + "/check", "unknown check \"" + test.check + "\" (known: " + known + ")");
        }
        test.meshes = v.strings(v.field(t, at, "meshes"), at + "/meshes");
        if (test.meshes.empty()) v.fail(at + "/meshes", "name at least one mesh");
        for (std::size_t m = 0; m < test.meshes.size(); ++m)
            if (meshes.resolve(test.meshes[m]).empty())
                v.fail(at + "/meshes/" + std::to_string(m), "unknown mesh \"" + test.meshes[m] + "\" (not in meshes/manifest.json and no such file)");
        if (t.contains("params")) {
            test.params = t["params"];
            if (!test.params.is_object()) v.fail(at + "/params", "expected an object");
        }
        for (const auto& [key, value] : test.params.items()) {
            const auto p = std::find_if(kind->params.begin(), kind->params.end(), [&](const ParamSpec& s) { return s.name == key; });
            if (p == kind->params.end()) v.fail(at + "/params/" + key, "check \"" + test.check + "\" has no parameter \"" + key + "\"");
            if (!hasType(value, p->type)) v.fail(at + "/params/" + key, std::string("expected ") + typeName(p->type));
        }
        for (const ParamSpec& p : kind->params)
            if (p.required && !test.params.contains(p.name)) v.fail(at + "/params", "missing parameter \"" + p.name + "\" (" + p.doc + ")");
        if (kind->taskParams) {
            try {
                kind->taskParams(test.params);
            } catch (const std::exception& e) {
                v.fail(at + "/params", e.what());
            }
        }
        if (const auto* x = get("tolerance")) test.tolerance = v.number(*x, where("tolerance"), 0.0, false);
        if (const auto* x = get("points")) test.points = v.number(*x, where("points"), 0.0, false);
        if (const auto* x = get("timeout_s")) test.timeoutSeconds = v.number(*x, where("timeout_s"), 0.0, true);
        if (const auto* x = get("memory_mb")) {
            if (!x->is_number_integer()) v.fail(where("memory_mb"), "expected an integer");
            test.memoryMegabytes = static_cast<long>(v.number(*x, where("memory_mb"), 16.0, false));
        }
        if (const auto* x = get("visibility")) {
            test.visibility = v.string(*x, where("visibility"));
            if (!kVisibilities.count(test.visibility))
                v.fail(where("visibility"), "must be one of visible, hidden, after_due_date, after_published");
        }
        if (const auto* x = get("hint")) test.hint = v.string(*x, where("hint"));
        if (const auto* x = get("tags")) test.tags = v.strings(*x, where("tags"));
        spec.tests.push_back(std::move(test));
    }
    return spec;
}

}  // namespace dec::grader
