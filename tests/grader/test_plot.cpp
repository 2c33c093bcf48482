// grade --plot's SVG: points placed on log-log axes, the reference slope, bad values refused.
#include <grader/Plot.h>

#include <catch2/catch.hpp>

#include <cmath>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

using namespace dec::grader;

namespace {

struct Segment {
    double x1, y1, x2, y2;
    double slope() const { return (y2 - y1) / (x2 - x1); }
};

// The polyline of the measurements, as pixel coordinates.
std::vector<std::pair<double, double>> measuredPixels(const std::string& svg)
{
    std::smatch m;
    REQUIRE(std::regex_search(svg, m, std::regex("<polyline[^>]*points=\"([^\"]*)\"")));
    std::vector<std::pair<double, double>> out;
    std::istringstream in(m[1].str());
    for (std::string pair; in >> pair;) {
        const auto comma = pair.find(',');
        out.push_back({std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))});
    }
    return out;
}

Segment referenceLine(const std::string& svg)
{
    std::smatch m;
    REQUIRE(std::regex_search(svg, m,
                              std::regex("<line clip-path=\"url\\(#area\\)\" x1=\"([-0-9.]+)\" y1=\"([-0-9.]+)\" x2=\"([-0-9.]+)\" "
                                         "y2=\"([-0-9.]+)\"")));
    return {std::stod(m[1]), std::stod(m[2]), std::stod(m[3]), std::stod(m[4])};
}

nlohmann::json powerLaw(double order, int n)
{
    std::vector<double> x, y;
    std::vector<std::string> labels;
    for (int k = 0; k < n; ++k) {
        x.push_back(std::pow(0.5, k));
        y.push_back(0.3 * std::pow(x.back(), order));
        labels.push_back("mesh-" + std::to_string(k));
    }
    return convergenceMeasurements("title <&>", "h", "error", 2.0, labels, x, y);
}

}  // namespace

TEST_CASE("log-log plot: a second-order error runs parallel to the slope-2 line, a first-order one does not", "[grader][plot]")
{
    const std::string second = logLogPlotSvg(powerLaw(2.0, 5));
    const auto points = measuredPixels(second);
    REQUIRE(points.size() == 5);
    const Segment reference = referenceLine(second);
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
        const Segment s{points[k].first, points[k].second, points[k + 1].first, points[k + 1].second};
        CHECK(s.slope() == Approx(reference.slope()).epsilon(0.01));
        CHECK(s.x2 < s.x1);  // finer meshes to the left
        CHECK(s.y2 > s.y1);  // smaller errors lower down (SVG y grows downwards)
    }
    const auto first = measuredPixels(logLogPlotSvg(powerLaw(1.0, 5)));
    const Segment s{first[0].first, first[0].second, first[1].first, first[1].second};
    CHECK(std::abs(s.slope() - referenceLine(logLogPlotSvg(powerLaw(1.0, 5))).slope()) > 0.2 * std::abs(s.slope()));
}

TEST_CASE("log-log plot: labels are escaped, every mesh is named and decades are ticked", "[grader][plot]")
{
    const std::string svg = logLogPlotSvg(powerLaw(2.0, 5));
    CHECK(svg.find("title &lt;&amp;&gt;") != std::string::npos);
    for (int k = 0; k < 5; ++k) CHECK(svg.find(">mesh-" + std::to_string(k) + "<") != std::string::npos);
    // y spans 0.3 down to 0.3/256: the decades 0.1, 0.01 and 10^-3 are labelled.
    CHECK(svg.find(">0.1<") != std::string::npos);
    CHECK(svg.find(">0.01<") != std::string::npos);
    CHECK(svg.find(">10<tspan dy=\"-6\" font-size=\"10\">-3</tspan><") != std::string::npos);
}

TEST_CASE("log-log plot: fewer than two points, zero, negative or NaN values are refused", "[grader][plot]")
{
    CHECK_THROWS_AS(logLogPlotSvg(powerLaw(2.0, 1)), std::invalid_argument);
    for (double bad : {0.0, -1.0, std::nan("")}) {
        nlohmann::json m = powerLaw(2.0, 3);
        m["points"][1]["y"] = bad;
        CHECK_THROWS_AS(logLogPlotSvg(m), std::invalid_argument);
    }
}
