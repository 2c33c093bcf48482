#pragma once
// The spec a student release ships: the same file with only the tests students may see.

#include "Spec.h"

#include <string>

namespace dec::grader {

// The text of the spec file `path` without the tests whose visibility (their own, or the
// defaults') is anything but "visible"; everything else is kept in its order, indented by two
// (the shipped specs' own layout, so a diff shows only the removed tests). Throws SpecError for
// a file that is not a valid spec.
std::string visibleSpecText(const std::string& path, const MeshCatalog& meshes);

}  // namespace dec::grader
