#include <dec/viewer/Colormap.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dec::viewer {
namespace {

struct Stop {
    double t;
    glm::vec3 color;
};

// Piecewise-linear interpolation between colour stops sorted by t.
glm::vec3 interpolate(const std::vector<Stop>& stops, double t)
{
    if (t <= stops.front().t) return stops.front().color;
    for (std::size_t i = 1; i < stops.size(); ++i) {
        if (t <= stops[i].t) {
            const float s = static_cast<float>((t - stops[i - 1].t) / (stops[i].t - stops[i - 1].t));
            return stops[i - 1].color * (1.0f - s) + stops[i].color * s;
        }
    }
    return stops.back().color;
}

const std::vector<Stop>& stopsFor(Colormap map)
{
    // Hand-picked stops (not taken from any published table).
    static const std::vector<Stop> sequential = {
        {0.00, {0.20f, 0.05f, 0.33f}}, {0.20, {0.25f, 0.25f, 0.58f}}, {0.40, {0.18f, 0.45f, 0.62f}},
        {0.60, {0.15f, 0.63f, 0.55f}}, {0.80, {0.50f, 0.80f, 0.30f}}, {1.00, {0.98f, 0.92f, 0.20f}}};
    static const std::vector<Stop> diverging = {
        {0.00, {0.13f, 0.25f, 0.65f}}, {0.25, {0.42f, 0.60f, 0.88f}}, {0.50, {0.95f, 0.95f, 0.93f}},
        {0.75, {0.93f, 0.55f, 0.40f}}, {1.00, {0.70f, 0.08f, 0.12f}}};
    static const std::vector<Stop> cyclic = {
        {0.000, {0.85f, 0.30f, 0.30f}}, {0.167, {0.85f, 0.70f, 0.25f}}, {0.333, {0.35f, 0.75f, 0.35f}},
        {0.500, {0.25f, 0.70f, 0.80f}}, {0.667, {0.35f, 0.40f, 0.85f}}, {0.833, {0.75f, 0.35f, 0.75f}},
        {1.000, {0.85f, 0.30f, 0.30f}}};
    switch (map) {
    case Colormap::Diverging: return diverging;
    case Colormap::Cyclic: return cyclic;
    default: return sequential;
    }
}

}  // namespace

glm::vec3 colormapColor(Colormap map, double t)
{
    if (std::isnan(t)) return {1.0f, 0.0f, 1.0f};
    if (map == Colormap::Cyclic) t -= std::floor(t);
    return interpolate(stopsFor(map), std::clamp(t, 0.0, 1.0));
}

ValueRange ValueRange::of(const std::vector<double>& values)
{
    ValueRange r{INFINITY, -INFINITY};
    for (double v : values) {
        if (!std::isfinite(v)) continue;
        r.min = std::min(r.min, v);
        r.max = std::max(r.max, v);
    }
    if (r.min > r.max) return {0.0, 1.0};
    return r;
}

ValueRange ValueRange::symmetric(const std::vector<double>& values, double quantile)
{
    std::vector<double> magnitudes;
    magnitudes.reserve(values.size());
    for (double v : values)
        if (std::isfinite(v)) magnitudes.push_back(std::abs(v));
    if (magnitudes.empty()) return {-1.0, 1.0};
    const double q = std::clamp(quantile, 0.0, 1.0);
    const std::size_t k = static_cast<std::size_t>(std::round(q * static_cast<double>(magnitudes.size() - 1)));
    std::nth_element(magnitudes.begin(), magnitudes.begin() + static_cast<long>(k), magnitudes.end());
    const double m = magnitudes[k];
    return m > 0 ? ValueRange{-m, m} : ValueRange{-1.0, 1.0};
}

std::string formatValue(double value)
{
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3g", std::abs(value) < 1e-300 ? 0.0 : value);
    return buffer;
}

}  // namespace dec::viewer
