#include "BuildFlavor.h"

bool dec::isReferenceBuild() { return false; }
