#pragma once
// Which exercise code a program was linked with. Each program is built twice, once with
// BuildFlavorStudent.cpp and once with BuildFlavorReference.cpp.

namespace dec {

// True when the program links solutions/ (the reference build), false for assignments/.
bool isReferenceBuild();

}  // namespace dec
