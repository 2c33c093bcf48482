#include <grader/Check.h>

#include <map>
#include <stdexcept>

namespace dec::grader {
namespace {

std::map<std::string, CheckKind>& checks()
{
    static std::map<std::string, CheckKind> all;
    return all;
}

}  // namespace

CheckRegistration::CheckRegistration(CheckKind kind)
{
    if (static_cast<bool>(kind.perMesh) == static_cast<bool>(kind.allMeshes))
        throw std::logic_error("check '" + kind.name + "' must define exactly one of perMesh and allMeshes");
    const std::string name = kind.name;
    checks()[name] = std::move(kind);
}

const CheckKind* findCheck(const std::string& name)
{
    auto it = checks().find(name);
    return it == checks().end() ? nullptr : &it->second;
}

std::vector<const CheckKind*> allChecks()
{
    std::vector<const CheckKind*> all;
    for (const auto& entry : checks()) all.push_back(&entry.second);
    return all;
}

std::string unmetRequirement(const Mesh& mesh, MeshRequirement r)
{
    const int b = mesh.nBoundaryLoops();
    const int g = mesh.genus();
    const std::string loops = std::to_string(b) + " boundary loop" + (b == 1 ? "" : "s");
    switch (r) {
    case MeshRequirement::Any: return {};
    case MeshRequirement::Closed: return b == 0 ? std::string() : "has " + loops + "; the test needs a closed surface";
    case MeshRequirement::WithBoundary: return b > 0 ? std::string() : "is closed; the test needs a surface with boundary";
    case MeshRequirement::DiskTopology:
        return b == 1 && g == 0 && mesh.connectedComponents() == 1
                   ? std::string()
                   : "has " + loops + " and genus " + std::to_string(g) + "; the test needs a topological disk";
    case MeshRequirement::GenusAtLeastOne:
        return g >= 1 ? std::string() : "has genus 0; the test needs a surface with handles (genus >= 1)";
    case MeshRequirement::Genus0Closed:
        return b == 0 && g == 0 ? std::string() : "is not a closed genus-0 surface (a topological sphere)";
    }
    return {};
}

}  // namespace dec::grader
