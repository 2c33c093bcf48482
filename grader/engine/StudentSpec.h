#pragma once
// The spec a student release ships: the same file with only the tests students may see.

#include "Spec.h"

#include <string>

namespace dec::grader {

// The text of the spec file `path` without the tests whose visibility (their own, or the
// defaults') is anything but "visible"; everything else is kept in its order. One test per line,
// so the result stays easy to read and to diff. Throws SpecError for a file that is not a spec.
std::string visibleSpecText(const std::string& path, const MeshCatalog& meshes);

}  // namespace dec::grader
