// meshes/ is what the generator makes: every entry of meshes/manifest.json is rebuilt from its
// recorded command through the code path of `dec generate` and compared byte for byte, and the
// recorded counts are checked against the shipped files.

#include "TestSupport.h"

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <nlohmann/json.hpp>

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

using namespace dec;

namespace {

std::string readText(const std::string& path)
{
    std::ifstream in(path, std::ios::binary);
    REQUIRE(in);
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

nlohmann::json manifest() { return nlohmann::json::parse(readText(test::sourcePath("meshes/manifest.json"))); }

// "dec generate KIND ARGS... -o meshes/FILE" → the words fromWords takes, and the output path.
std::pair<std::vector<std::string>, std::string> parseCommand(const std::string& command)
{
    std::istringstream in(command);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    REQUIRE(words.size() >= 5);
    REQUIRE(words[0] == "dec");
    REQUIRE(words[1] == "generate");
    REQUIRE(words[words.size() - 2] == "-o");
    return {std::vector<std::string>(words.begin() + 2, words.end() - 2), words.back()};
}

}  // namespace

TEST_CASE("manifest lists every shipped mesh and nothing else", "[generate][manifest]")
{
    const nlohmann::json m = manifest();
    REQUIRE(m.at("meshes").is_array());
    std::set<std::string> listed, names;
    for (const auto& entry : m.at("meshes")) {
        listed.insert(entry.at("file").get<std::string>());
        names.insert(entry.at("name").get<std::string>());
        CHECK(entry.at("file").get<std::string>() == entry.at("name").get<std::string>() + ".obj");
    }
    CHECK(names.size() == m.at("meshes").size());
    std::set<std::string> shipped;
    for (const auto& file : std::filesystem::directory_iterator(test::sourcePath("meshes")))
        if (file.path().extension() == ".obj") shipped.insert(file.path().filename().string());
    CHECK(shipped == listed);
    // What the course needs: a refinement sequence, genus 1-3, several boundary loops.
    for (const char* name : {"icosphere-1", "icosphere-5", "torus", "genus-2", "genus-3", "disk", "hemisphere",
                             "noisy-sphere", "curved-patch", "annulus", "disk-with-holes"})
        CHECK(names.count(name) == 1);
}

TEST_CASE("every shipped mesh is exactly what its recorded command generates", "[generate][manifest]")
{
    for (const auto& entry : manifest().at("meshes")) {
        const std::string file = entry.at("file");
        INFO(file << ": " << entry.at("command").get<std::string>());
        const auto [words, output] = parseCommand(entry.at("command"));
        CHECK(output == "meshes/" + file);
        const std::string regenerated = toOBJ(generate::fromWords(words));
        const std::string shipped = readText(test::meshPath(entry.at("name")));
        CHECK(regenerated.size() == shipped.size());
        CHECK(regenerated == shipped);
    }
}

TEST_CASE("manifest counts are what loading the shipped files reports", "[generate][manifest]")
{
    for (const auto& entry : manifest().at("meshes")) {
        INFO(entry.at("file").get<std::string>());
        const ReadResult r = readOBJ(test::meshPath(entry.at("name")));
        const Mesh& mesh = r.mesh;
        CHECK(r.warnings.empty());
        CHECK(entry.at("vertices") == mesh.nVertices());
        CHECK(entry.at("edges") == mesh.nEdges());
        CHECK(entry.at("faces") == mesh.nFaces());
        CHECK(entry.at("boundary_loops") == mesh.nBoundaryLoops());
        CHECK(entry.at("genus") == mesh.genus());
        CHECK(entry.at("euler_characteristic") == mesh.eulerCharacteristic());
        const int g = entry.at("genus"), b = entry.at("boundary_loops");
        const int chi = entry.at("vertices").get<int>() - entry.at("edges").get<int>() + entry.at("faces").get<int>();
        CHECK(chi == 2 - 2 * g - b);
        CHECK(mesh.connectedComponents() == 1);
    }
}

TEST_CASE("the icosphere refinement sequence doubles the frequency at every level", "[generate][manifest]")
{
    for (int level = 1; level <= 5; ++level) {
        INFO("icosphere-" << level);
        const Mesh m = test::shippedMesh("icosphere-" + std::to_string(level));
        const int n = 1 << level;
        CHECK(m.nFaces() == 20 * n * n);
    }
}
