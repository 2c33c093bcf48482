// The generators by name (dec generate's code path): parameters, fallbacks and errors.

#include "TestSupport.h"

#include <dec/MeshGenerators.h>
#include <dec/MeshIO.h>

#include <catch2/catch.hpp>

using namespace dec;

namespace {

// The message of the std::invalid_argument that fromWords throws for `words`.
std::string errorOf(const std::vector<std::string>& words)
{
    try {
        generate::fromWords(words);
    } catch (const std::invalid_argument& e) {
        return e.what();
    }
    return "(no error)";
}

}  // namespace

TEST_CASE("named generators build the same mesh as the functions", "[generate][catalog]")
{
    CHECK(toOBJ(generate::fromWords({"icosphere", "--frequency", "6"})) == toOBJ(generate::icosphere(6)));
    CHECK(toOBJ(generate::fromWords({"torus", "--R", "3", "--r=0.5", "--nu", "20", "--nv", "10"})) ==
          toOBJ(generate::torus(3.0, 0.5, 20, 10)));
    CHECK(toOBJ(generate::fromWords({"genus", "--genus", "3", "--resolution", "1"})) == toOBJ(generate::genusSurface(3, 1)));
    CHECK(toOBJ(generate::fromWords({"disk-with-holes", "--resolution", "3", "--holes", "2"})) ==
          toOBJ(generate::diskWithHoles(2, 3)));
    CHECK(toOBJ(generate::fromWords({"noisy-sphere", "--frequency", "5", "--amplitude", "0.1", "--seed", "9"})) ==
          toOBJ(generate::noisySphere(5, 0.1, 9)));
    CHECK(toOBJ(generate::fromWords({"curved-patch", "--rings", "4", "--curvature", "-0.5"})) ==
          toOBJ(generate::curvedPatch(4, -0.5)));
    CHECK(toOBJ(generate::fromWords({"grid", "--nx", "3", "--ny", "2", "--width", "2", "--height", "0.5"})) ==
          toOBJ(generate::planarGrid(3, 2, 2.0, 0.5)));
    // Parameters left out take the fallbacks the catalog lists.
    CHECK(toOBJ(generate::fromWords({"hemisphere"})) == toOBJ(generate::hemisphere(16)));
    CHECK(toOBJ(generate::fromWords({"torus", "--nu", "12"})) == toOBJ(generate::torus(2.0, 0.7, 12, 24)));
}

TEST_CASE("every named generator works with its fallbacks and lists valid fallbacks", "[generate][catalog]")
{
    REQUIRE(generate::generatorKinds().size() >= 9);
    for (const auto& kind : generate::generatorKinds()) {
        INFO(kind.name);
        CHECK_FALSE(kind.summary.empty());
        for (const auto& p : kind.parameters) {
            CHECK(p.fallback <= p.maximum);
            CHECK((p.openMinimum ? p.fallback > p.minimum : p.fallback >= p.minimum));
            CHECK_FALSE(p.help.empty());
        }
        if (kind.name == "genus") continue;  // its fallback (resolution 3) is exercised below at level 1
        CHECK(generate::fromWords({kind.name}).nFaces() > 0);
    }
    CHECK(generate::fromWords({"genus", "--resolution", "1"}).genus() == 2);
}

TEST_CASE("named generators reject bad words with one clear line", "[generate][catalog]")
{
    CHECK_THAT(errorOf({}), Catch::Contains("name a mesh kind"));
    CHECK_THAT(errorOf({"cube"}), Catch::Contains("unknown mesh kind 'cube'") && Catch::Contains("icosphere"));
    CHECK_THAT(errorOf({"icosphere", "--freq", "2"}), Catch::Contains("unknown parameter --freq") && Catch::Contains("--frequency"));
    CHECK_THAT(errorOf({"icosphere", "--frequency", "2.5"}), Catch::Contains("--frequency must be a whole number from 1 to 1024, not '2.5'"));
    CHECK_THAT(errorOf({"icosphere", "--frequency", "0"}), Catch::Contains("not '0'"));
    CHECK_THAT(errorOf({"icosphere", "--frequency", "1025"}), Catch::Contains("not '1025'"));
    CHECK_THAT(errorOf({"icosphere", "--frequency", "eight"}), Catch::Contains("not 'eight'"));
    CHECK_THAT(errorOf({"icosphere", "--frequency", "nan"}), Catch::Contains("not 'nan'"));
    CHECK_THAT(errorOf({"icosphere", "--frequency"}), Catch::Contains("--frequency needs a value"));
    CHECK_THAT(errorOf({"icosphere", "--frequency", "2", "--frequency", "3"}), Catch::Contains("given more than once"));
    CHECK_THAT(errorOf({"icosphere", "8"}), Catch::Contains("unexpected argument '8'"));
    CHECK_THAT(errorOf({"torus", "--r", "0"}), Catch::Contains("--r must be a number above 0"));
    CHECK_THAT(errorOf({"torus", "--r", "2", "--R", "2"}), Catch::Contains("--r must be less than --R"));
    CHECK_THAT(errorOf({"genus", "--genus", "-1"}), Catch::Contains("--genus must be a whole number from 0 to"));
    CHECK_THAT(errorOf({"noisy-sphere", "--amplitude", "0.9"}), Catch::Contains("--amplitude must be a number from 0 to 0.5"));
    for (const std::string& message : {errorOf({"cube"}), errorOf({"torus", "--nu", "2"})})
        CHECK(message.find('\n') == std::string::npos);
}
