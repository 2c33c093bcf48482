#include <catch2/catch.hpp>

#include <dec/viewer/Colormap.h>

#include <cmath>
#include <limits>

using namespace dec::viewer;

namespace {
float luma(const glm::vec3& c) { return 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b; }
}

TEST_CASE("the sequential colormap gets lighter all the way", "[viewer][colormap]")
{
    float previous = -1.0f;
    for (int i = 0; i <= 100; ++i) {
        const float l = luma(colormapColor(Colormap::Sequential, i / 100.0));
        CHECK(l > previous);
        previous = l;
    }
    CHECK(luma(colormapColor(Colormap::Sequential, 1.0)) - luma(colormapColor(Colormap::Sequential, 0.0)) > 0.6f);
}

TEST_CASE("the diverging colormap is light in the middle, blue below and red above", "[viewer][colormap]")
{
    const glm::vec3 middle = colormapColor(Colormap::Diverging, 0.5);
    CHECK(std::min({middle.r, middle.g, middle.b}) > 0.9f);
    const glm::vec3 low = colormapColor(Colormap::Diverging, 0.0), high = colormapColor(Colormap::Diverging, 1.0);
    CHECK(low.b > low.r + 0.3f);
    CHECK(high.r > high.b + 0.3f);
    // Lightness falls off symmetrically enough that neither side dominates.
    CHECK(std::abs(luma(colormapColor(Colormap::Diverging, 0.2)) - luma(colormapColor(Colormap::Diverging, 0.8))) < 0.15f);
}

TEST_CASE("colormaps clamp, wrap and flag NaN", "[viewer][colormap]")
{
    CHECK(colormapColor(Colormap::Sequential, -3.0) == colormapColor(Colormap::Sequential, 0.0));
    CHECK(colormapColor(Colormap::Sequential, 7.0) == colormapColor(Colormap::Sequential, 1.0));
    CHECK(colormapColor(Colormap::Cyclic, 1.25) == colormapColor(Colormap::Cyclic, 0.25));
    CHECK(colormapColor(Colormap::Cyclic, 0.0) == colormapColor(Colormap::Cyclic, 1.0 - 1e-12));
    CHECK(colormapColor(Colormap::Diverging, std::nan("")) == glm::vec3(1, 0, 1));
}

TEST_CASE("value ranges skip non-finite values", "[viewer][colormap]")
{
    const double inf = std::numeric_limits<double>::infinity();
    const ValueRange r = ValueRange::of({3.0, std::nan(""), -2.0, inf, 5.0});
    CHECK(r.min == -2.0);
    CHECK(r.max == 5.0);
    CHECK(r.normalize(1.5) == Approx(0.5));
    const ValueRange s = ValueRange::symmetric({0.5, -4.0, 1.0, -inf});
    CHECK(s.min == -4.0);
    CHECK(s.max == 4.0);
    // The median magnitude of {1, 2, 3, 4, 100} is 3: a quantile ignores the spike.
    CHECK(ValueRange::symmetric({1, -2, 3, 4, -100}, 0.5).max == 3.0);
    CHECK(ValueRange::of({}).max > ValueRange::of({}).min);
    CHECK(ValueRange{2.0, 2.0}.normalize(2.0) == 0.5);
}

TEST_CASE("legend numbers have three significant digits", "[viewer][colormap]")
{
    CHECK(formatValue(0.012345) == "0.0123");
    CHECK(formatValue(-1234567.0) == "-1.23e+06");
    CHECK(formatValue(0.0) == "0");
}
