#pragma once
// Colormaps for scalar fields on the surface, and the value range mapped onto them.

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace dec::viewer {

enum class Colormap {
    Sequential,  // dark violet -> blue -> teal -> green -> yellow; lightness rises monotonically
    Diverging,   // blue -> near-white -> red; for signed data centred on zero
    Cyclic,      // a closed loop of hues; for angles
};

// The colour of t in [0, 1] (clamped; NaN gives magenta so it stands out).
glm::vec3 colormapColor(Colormap map, double t);

// The interval of values spread over a colormap. `min == max` is allowed (everything maps to 0.5).
struct ValueRange {
    double min = 0.0;
    double max = 1.0;

    // Position of value in the range, in [0, 1] (not clamped).
    double normalize(double value) const { return max > min ? (value - min) / (max - min) : 0.5; }

    // The smallest and largest finite values (0..1 when there are none).
    static ValueRange of(const std::vector<double>& values);
    // [−m, m] with m the largest finite |value| (the `quantile` fraction of them, to ignore spikes).
    static ValueRange symmetric(const std::vector<double>& values, double quantile = 1.0);
};

// Number formatting for legends: 3 significant digits, no trailing noise ("-0.0123", "1.5e+04").
std::string formatValue(double value);

}  // namespace dec::viewer
