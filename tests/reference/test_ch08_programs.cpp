// Chapter 8 programs: dec operators, hodge, generators, harmonic, connection (reference build).

#include "TestSupport.h"
#include "test_ch08_meshes.h"

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace dec;

namespace {

struct Run {
    int status;
    std::string output;  // stdout and stderr
};

Run runDec(const std::string& arguments)
{
    const std::string program = std::string(DEC_BINARY_DIR) + "/bin/dec-reference";
    REQUIRE(std::filesystem::exists(program));  // build the dec-reference target first
    FILE* pipe = popen((program + " " + arguments + " 2>&1").c_str(), "r");
    REQUIRE(pipe != nullptr);
    std::string output;
    char buffer[4096];
    while (std::fgets(buffer, sizeof buffer, pipe)) output += buffer;
    const int status = pclose(pipe);
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

std::string scratch(const std::string& name)
{
    const std::filesystem::path dir = std::filesystem::path(DEC_BINARY_DIR) / "test-scratch" / "ch08";
    std::filesystem::create_directories(dir);
    return (dir / name).string();
}

std::string writeMesh(const Mesh& m, const std::string& name)
{
    const std::string path = scratch(name + ".obj");
    writeOBJ(m, path);
    return path;
}

std::vector<std::string> lines(const std::string& path)
{
    std::ifstream in(path);
    std::vector<std::string> result;
    for (std::string line; std::getline(in, line);) result.push_back(line);
    return result;
}

}  // namespace

TEST_CASE("dec operators writes five Matrix Market files with the right sizes", "[ch08][programs]")
{
    const Mesh m = generate::hemisphere(3);
    const std::string mesh = writeMesh(m, "hemisphere3");
    const std::string dir = scratch("operators");
    const Run r = runDec("operators " + mesh + " --out-dir " + dir);
    INFO(r.output);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.output, Catch::Contains("max |d1 d0| = 0"));
    const struct {
        const char* name;
        int rows, cols, entries;
    } expected[] = {{"d0", m.nEdges(), m.nVertices(), 2 * m.nEdges()},
                    {"d1", m.nFaces(), m.nEdges(), 3 * m.nFaces()},
                    {"star0", m.nVertices(), m.nVertices(), m.nVertices()},
                    {"star1", m.nEdges(), m.nEdges(), m.nEdges()},
                    {"star2", m.nFaces(), m.nFaces(), m.nFaces()}};
    for (const auto& e : expected) {
        const auto text = lines(dir + "/" + e.name + ".mtx");
        INFO(e.name);
        REQUIRE(text.size() > 3);
        CHECK(text[0] == "%%MatrixMarket matrix coordinate real general");
        std::size_t header = 1;
        while (header < text.size() && text[header][0] == '%') ++header;
        std::istringstream sizes(text[header]);
        int rows = 0, cols = 0, entries = 0;
        sizes >> rows >> cols >> entries;
        CHECK(rows == e.rows);
        CHECK(cols == e.cols);
        CHECK(entries == e.entries);
        CHECK(static_cast<int>(text.size() - header - 1) == e.entries);
    }
    CHECK(static_cast<int>(lines(dir + "/edges.csv").size()) == m.nEdges() + 1);
}

TEST_CASE("dec hodge writes one row per edge whose parts add up to omega", "[ch08][programs]")
{
    const Mesh m = test::twistedTorus(2.0, 0.8, 16, 10);
    const std::string mesh = writeMesh(m, "twisted-torus");
    const std::string out = scratch("hodge.csv");
    const Run r = runDec("hodge " + mesh + " -o " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    const auto text = lines(out);
    REQUIRE(static_cast<int>(text.size()) == m.nEdges() + 1);
    CHECK(text[0] == "edge,tail,tip,omega,exact,coexact,harmonic");
    double harmonic = 0.0;
    for (std::size_t i = 1; i < text.size(); ++i) {
        std::istringstream row(text[i]);
        std::vector<double> v;
        for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
        REQUIRE(v.size() == 7);
        CHECK(v[3] == Approx(v[4] + v[5] + v[6]).margin(1e-10));
        harmonic = std::max(harmonic, std::abs(v[6]));
    }
    CHECK(harmonic > 1e-2);  // the built-in field has a harmonic part on a torus

    // A field from a file: one value per edge; a wrong count is one clear line.
    const std::string field = scratch("field.txt");
    {
        std::ofstream f(field);
        for (int e = 0; e < m.nEdges() - 1; ++e) f << 0.5 * e << '\n';
    }
    const Run bad = runDec("hodge " + mesh + " --field " + field + " -o " + out);
    CHECK(bad.status == 1);
    CHECK_THAT(bad.output, Catch::Contains(std::to_string(m.nEdges() - 1) + " values, but the mesh has " +
                                           std::to_string(m.nEdges()) + " edges"));
}

TEST_CASE("dec generators and dec harmonic on a genus-2 surface", "[ch08][programs]")
{
    const Mesh m = test::holedPlate(2);
    const std::string mesh = writeMesh(m, "genus2");
    const std::string loops = scratch("generators.json");
    Run r = runDec("generators " + mesh + " -o " + loops);
    INFO(r.output);
    REQUIRE(r.status == 0);
    std::ifstream in(loops);
    const nlohmann::json doc = nlohmann::json::parse(in);
    CHECK(doc["genus"] == 2);
    REQUIRE(doc["generators"].size() == 4);
    for (const auto& g : doc["generators"]) {
        const auto faces = g["faces"].get<std::vector<int>>();
        const auto halfedges = g["halfedges"].get<std::vector<int>>();
        REQUIRE(faces.size() == halfedges.size());
        for (std::size_t i = 0; i < faces.size(); ++i) {
            CHECK(m.halfedge(halfedges[i]).face().index() == faces[i]);
            CHECK(m.halfedge(halfedges[(i + 1) % faces.size()]).flip().face().index() == faces[i]);
        }
    }
    const std::string forms = scratch("harmonic.csv");
    r = runDec("harmonic " + mesh + " -o " + forms);
    REQUIRE(r.status == 0);
    const auto text = lines(forms);
    REQUIRE(static_cast<int>(text.size()) == m.nEdges() + 1);
    CHECK(text[0] == "edge,tail,tip,gamma0,gamma1,gamma2,gamma3");

    const Run open = runDec("generators " + writeMesh(generate::disk(2), "disk2") + " -o " + loops);
    CHECK(open.status == 1);
    CHECK_THAT(open.output, Catch::Contains("closed surface"));
}

TEST_CASE("dec connection: unit vectors per face, and clear errors for bad singularities", "[ch08][programs]")
{
    const Mesh m = generate::icosphere(3);
    const std::string mesh = writeMesh(m, "icosphere3");
    const std::string out = scratch("connection.json");
    const Run r = runDec("connection " + mesh + " --singularity 0:1 --singularity 7:1 -o " + out);
    INFO(r.output);
    REQUIRE(r.status == 0);
    std::ifstream in(out);
    const nlohmann::json doc = nlohmann::json::parse(in);
    REQUIRE(static_cast<int>(doc["directions"].size()) == m.nFaces());
    REQUIRE(static_cast<int>(doc["angles"].size()) == m.nEdges());
    for (const auto& d : doc["directions"]) CHECK(Vector3(d[0], d[1], d[2]).norm() == Approx(1.0).margin(1e-12));
    CHECK(doc["singularities"].size() == 2);

    const Run sum = runDec("connection " + mesh + " --singularity 0:1 -o " + out);
    CHECK(sum.status == 2);
    CHECK_THAT(sum.output, Catch::Contains("sum to 1") && Catch::Contains("must sum to 2"));
    const Run missing = runDec("connection " + mesh + " --singularity 99999:2 -o " + out);
    CHECK(missing.status == 2);
    CHECK_THAT(missing.output, Catch::Contains("vertex 99999 does not exist"));
    const Run malformed = runDec("connection " + mesh + " --singularity 3 -o " + out);
    CHECK(malformed.status == 2);
    CHECK_THAT(malformed.output, Catch::Contains("expected VERTEX:INDEX"));
}
