#include "GraderKit.h"

#include <nlohmann/json.hpp>

#include <sys/stat.h>

#include <fstream>
#include <stdexcept>

namespace dec::grader {
namespace {

bool exists(const std::string& path)
{
    struct stat s {};
    return stat(path.c_str(), &s) == 0;
}

std::vector<std::string> strings(const nlohmann::json& j, const std::string& key, const std::string& file)
{
    if (!j.contains(key) || !j[key].is_array()) throw std::runtime_error(file + ": /" + key + ": expected an array of strings");
    std::vector<std::string> out;
    for (const auto& item : j[key]) {
        if (!item.is_string()) throw std::runtime_error(file + ": /" + key + ": expected an array of strings");
        if (!item.get<std::string>().empty()) out.push_back(item.get<std::string>());
    }
    return out;
}

}  // namespace

GraderKit GraderKit::load(const std::string& path)
{
    std::ifstream in(path);
    if (!in) throw std::runtime_error(path + ": cannot open the grader kit (configure the main build with CMake first)");
    const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
    if (!j.is_object()) throw std::runtime_error(path + ": not a valid grader kit");
    GraderKit kit;
    kit.path = path;
    kit.compiler = j.value("compiler", "");
    kit.sourceDir = j.value("source_dir", "");
    kit.prebuiltRunners = j.value("prebuilt_runners", "");
    kit.haveSolutions = j.value("have_solutions", false);
    kit.includeDirs = strings(j, "include_dirs", path);
    kit.compileArguments = strings(j, "compile_flags", path);
    for (const std::string& o : strings(j, "compile_options", path)) kit.compileArguments.push_back(o);
    for (const std::string& d : strings(j, "definitions", path)) kit.compileArguments.push_back("-D" + d);
    for (const std::string& dir : kit.includeDirs) {
        // Project folders as -I, system ones as -isystem, as CMake does for imported targets.
        const bool own = !kit.sourceDir.empty() && dir.rfind(kit.sourceDir + "/", 0) == 0;
        kit.compileArguments.push_back(own ? "-I" : "-isystem");
        kit.compileArguments.push_back(dir);
    }
    kit.linkFlags = strings(j, "link_flags", path);
    kit.taskObjects = strings(j, "task_objects", path);
    kit.libraries = strings(j, "libraries", path);
    if (kit.compiler.empty() || kit.taskObjects.empty()) throw std::runtime_error(path + ": no compiler or no runner objects");
    if (!j.contains("units") || !j["units"].is_array()) throw std::runtime_error(path + ": /units: expected an array");
    for (const auto& u : j["units"]) {
        KitUnit unit;
        unit.id = u.value("id", "");
        const std::string name = u.value("unit", "");
        const std::size_t slash = name.find('/');
        if (unit.id.empty() || slash == std::string::npos) throw std::runtime_error(path + ": /units: a unit without id or chapter/file name");
        unit.chapter = name.substr(0, slash);
        unit.file = name.substr(slash + 1);
        unit.stubObject = u.value("stub_object", "");
        unit.referenceObject = u.value("reference_object", "");
        kit.units.push_back(unit);
    }
    for (const std::string& file : kit.linkInputs())
        if (file[0] == '/' && !exists(file))
            throw std::runtime_error(file + " is missing: build the project first (cmake --build <build> --target grading)");
    return kit;
}

const KitUnit* GraderKit::unit(const std::string& id) const
{
    for (const KitUnit& u : units)
        if (u.id == id) return &u;
    return nullptr;
}

std::vector<std::string> GraderKit::linkInputs() const
{
    std::vector<std::string> files = taskObjects;
    for (const KitUnit& u : units) {
        files.push_back(u.stubObject);
        if (!u.referenceObject.empty()) files.push_back(u.referenceObject);
    }
    for (const std::string& l : libraries)
        if (!l.empty() && l[0] == '/') files.push_back(l);
    return files;
}

}  // namespace dec::grader
