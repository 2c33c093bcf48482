#pragma once
// Helpers shared by the test suites: where the shipped meshes and test data live, and small
// meshes built in code.

#include <dec/Mesh.h>
#include <dec/MeshIO.h>

#include <string>

namespace dec::test {

inline std::string sourcePath(const std::string& relative) { return std::string(DEC_SOURCE_DIR) + "/" + relative; }
inline std::string meshPath(const std::string& name) { return sourcePath("meshes/" + name + ".obj"); }
inline std::string dataPath(const std::string& name) { return sourcePath("tests/data/" + name); }
inline Mesh shippedMesh(const std::string& name) { return loadMesh(meshPath(name)); }

// A unit right isosceles triangle (0,0,0), (1,0,0), (0,1,0).
inline Mesh singleTriangle()
{
    return Mesh({Vector3(0, 0, 0), Vector3(1, 0, 0), Vector3(0, 1, 0)}, {{0, 1, 2}});
}

// A regular octahedron with vertices at ±e_i: closed, genus 0, every face equilateral.
inline Mesh octahedron()
{
    return Mesh({Vector3(1, 0, 0), Vector3(-1, 0, 0), Vector3(0, 1, 0), Vector3(0, -1, 0), Vector3(0, 0, 1), Vector3(0, 0, -1)},
                {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}});
}

}  // namespace dec::test
