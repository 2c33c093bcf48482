// The generators by name, with their parameters, ranges and fallbacks: one table shared by
// `dec generate`, scripts/make-meshes (through dec) and the test that regenerates meshes/.

#include <dec/MeshGenerators.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

namespace dec::generate {
namespace {

using Values = std::map<std::string, double>;

struct CatalogEntry {
    GeneratorKind kind;
    std::function<Mesh(const Values&)> make;
};

int whole(const Values& v, const char* name) { return static_cast<int>(v.at(name)); }

GeneratorParameter wholeParameter(std::string name, double fallback, double minimum, double maximum, std::string help)
{
    return {std::move(name), true, fallback, minimum, maximum, false, std::move(help)};
}

GeneratorParameter realParameter(std::string name, double fallback, double minimum, double maximum, bool openMinimum,
                                 std::string help)
{
    return {std::move(name), false, fallback, minimum, maximum, openMinimum, std::move(help)};
}

GeneratorParameter lengthParameter(std::string name, double fallback, std::string help)
{
    return realParameter(std::move(name), fallback, 0.0, 1e6, true, std::move(help));
}

const std::vector<CatalogEntry>& catalog()
{
    static const std::vector<CatalogEntry> entries = {
        {{"icosphere", "unit geodesic sphere, F = 20·frequency²",
          {wholeParameter("frequency", 8, 1, 1024, "segments along each icosahedron edge (2^k: k rounds of 1-to-4 splits)")}},
         [](const Values& v) { return icosphere(whole(v, "frequency")); }},
        {{"torus", "torus around the z axis, genus 1",
          {lengthParameter("R", 2.0, "distance from the axis to the centre of the tube"),
           lengthParameter("r", 0.7, "tube radius (less than R)"),
           wholeParameter("nu", 48, 3, 4096, "segments around the axis"),
           wholeParameter("nv", 24, 3, 4096, "segments around the tube"),
           wholeParameter("stagger", 0, 0, 1, "1: every other ring shifted half a step (even nu; no zero cotan weights)")}},
         [](const Values& v) {
             if (!(v.at("r") < v.at("R"))) throw std::invalid_argument("torus: --r must be less than --R");
             return torus(v.at("R"), v.at("r"), whole(v, "nu"), whole(v, "nv"), whole(v, "stagger") == 1);
         }},
        {{"genus", "closed smooth surface of any genus (a slab with tunnels, Loop-subdivided)",
          {wholeParameter("genus", 2, 0, 16, "number of handles"),
           wholeParameter("resolution", 3, 0, 6, "rounds of Loop subdivision; F = (72·genus + 56)·4^resolution")}},
         [](const Values& v) { return genusSurface(whole(v, "genus"), whole(v, "resolution")); }},
        {{"disk", "flat unit disk, one boundary loop",
          {wholeParameter("rings", 16, 1, 2048, "concentric rings; F = 6·rings²")}},
         [](const Values& v) { return disk(whole(v, "rings")); }},
        {{"hemisphere", "upper unit hemisphere, boundary on the equator",
          {wholeParameter("rings", 16, 1, 2048, "concentric rings; F = 6·rings²")}},
         [](const Values& v) { return hemisphere(whole(v, "rings")); }},
        {{"curved-patch", "disk lifted to the saddle z = curvature·(x² − 2y²)/2, for flattening",
          {wholeParameter("rings", 16, 1, 2048, "concentric rings; F = 6·rings²"),
           realParameter("curvature", 1.0, -100.0, 100.0, false, "height factor (0 gives the flat disk)")}},
         [](const Values& v) { return curvedPatch(whole(v, "rings"), v.at("curvature")); }},
        {{"noisy-sphere", "icosphere with radial noise, for smoothing",
          {wholeParameter("frequency", 16, 1, 1024, "as for icosphere"),
           realParameter("amplitude", 0.05, 0.0, 0.5, false, "largest relative change of a vertex's radius"),
           wholeParameter("seed", 1, 0, 4294967295.0, "seed of the deterministic noise")}},
         [](const Values& v) {
             return noisySphere(whole(v, "frequency"), v.at("amplitude"), static_cast<unsigned>(v.at("seed")));
         }},
        {{"disk-with-holes", "flat region with round holes (1: an annulus; k ≥ 2: a row of holed squares)",
          {wholeParameter("holes", 3, 0, 16, "number of holes, each a boundary loop"),
           wholeParameter("resolution", 6, 1, 512, "layers of cells around each hole")}},
         [](const Values& v) { return diskWithHoles(whole(v, "holes"), whole(v, "resolution")); }},
        {{"grid", "flat rectangle of nx × ny cells, two triangles each",
          {wholeParameter("nx", 16, 1, 4096, "cells along x"), wholeParameter("ny", 16, 1, 4096, "cells along y"),
           lengthParameter("width", 1.0, "extent along x"), lengthParameter("height", 1.0, "extent along y")}},
         [](const Values& v) { return planarGrid(whole(v, "nx"), whole(v, "ny"), v.at("width"), v.at("height")); }},
    };
    return entries;
}

std::string show(double x)
{
    std::ostringstream out;
    out.precision(12);
    out << x;
    return out.str();
}

std::string rangeText(const GeneratorParameter& p)
{
    if (p.whole) return "a whole number from " + show(p.minimum) + " to " + show(p.maximum);
    return std::string("a number ") + (p.openMinimum ? "above " : "from ") + show(p.minimum) + (p.openMinimum ? " up to " : " to ") +
           show(p.maximum);
}

double parseValue(const std::string& kind, const GeneratorParameter& p, const std::string& text)
{
    const std::string what = kind + ": --" + p.name + " must be " + rangeText(p) + ", not '" + text + "'";
    char* end = nullptr;
    errno = 0;
    const double x = std::strtod(text.c_str(), &end);
    const bool parsed = !text.empty() && end == text.c_str() + text.size() && errno != ERANGE && std::isfinite(x) &&
                        text.find_first_of("xX") == std::string::npos;
    if (!parsed || (p.whole && x != std::floor(x))) throw std::invalid_argument(what);
    if (x > p.maximum || x < p.minimum || (p.openMinimum && x == p.minimum)) throw std::invalid_argument(what);
    return x;
}

std::string kindList()
{
    std::string names;
    for (const auto& e : catalog()) names += (names.empty() ? "" : ", ") + e.kind.name;
    return names;
}

}  // namespace

const std::vector<GeneratorKind>& generatorKinds()
{
    static const std::vector<GeneratorKind> kinds = [] {
        std::vector<GeneratorKind> all;
        for (const auto& e : catalog()) all.push_back(e.kind);
        return all;
    }();
    return kinds;
}

Mesh fromWords(const std::vector<std::string>& words)
{
    if (words.empty()) throw std::invalid_argument("name a mesh kind (" + kindList() + ")");
    const std::string& kind = words.front();
    const CatalogEntry* entry = nullptr;
    for (const auto& e : catalog())
        if (e.kind.name == kind) entry = &e;
    if (!entry) throw std::invalid_argument("unknown mesh kind '" + kind + "' (kinds: " + kindList() + ")");

    std::map<std::string, std::string> given;
    for (std::size_t i = 1; i < words.size(); ++i) {
        std::string name = words[i], text;
        if (name.rfind("--", 0) != 0) throw std::invalid_argument(kind + ": unexpected argument '" + name + "'");
        name = name.substr(2);
        const auto eq = name.find('=');
        if (eq != std::string::npos) {
            text = name.substr(eq + 1);
            name = name.substr(0, eq);
        } else {
            if (i + 1 >= words.size()) throw std::invalid_argument(kind + ": --" + name + " needs a value");
            text = words[++i];
        }
        if (!given.emplace(name, text).second) throw std::invalid_argument(kind + ": --" + name + " given more than once");
    }

    Values values;
    for (const GeneratorParameter& p : entry->kind.parameters) {
        const auto it = given.find(p.name);
        values[p.name] = it == given.end() ? p.fallback : parseValue(kind, p, it->second);
        if (it != given.end()) given.erase(it);
    }
    if (!given.empty()) {
        std::string known;
        for (const GeneratorParameter& p : entry->kind.parameters) known += (known.empty() ? "--" : ", --") + p.name;
        throw std::invalid_argument(kind + ": unknown parameter --" + given.begin()->first + " (parameters: " + known + ")");
    }
    return entry->make(values);
}

}  // namespace dec::generate
