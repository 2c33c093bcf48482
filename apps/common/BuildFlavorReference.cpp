#include "BuildFlavor.h"

bool dec::isReferenceBuild() { return true; }
