// tinyobjloader compiled from Debian's header inside the fuzz build, so that the sanitizers
// and libFuzzer's coverage see its code too (the main build links Debian's library).
#define TINYOBJLOADER_IMPLEMENTATION
#include <tiny_obj_loader.h>
