#include <dec/viewer/Mode.h>

namespace dec::viewer {

std::string lookName(Look look)
{
    switch (look) {
    case Look::Colormap: return "colormap";
    case Look::Lines: return "lines";
    case Look::Texture: return "texture";
    default: return "shaded";
    }
}

}  // namespace dec::viewer
