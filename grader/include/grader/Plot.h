#pragma once
// Log-log plots of a check's measurements (convergence under refinement) as standalone SVG, for
// `grade --plot` and the handouts. The measurements are JSON:
//   {"title": "...", "x_label": "...", "y_label": "...", "reference_order": 2,
//    "points": [{"label": "icosphere-1", "x": 0.5, "y": 0.01}, ...]}

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace dec::grader {

// Measurements of one refinement study: x (mesh size) and y (error) per mesh, in mesh order.
nlohmann::json convergenceMeasurements(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                                       double referenceOrder, const std::vector<std::string>& labels,
                                       const std::vector<double>& x, const std::vector<double>& y);

// An SVG document plotting the points on log-log axes with decade ticks, plus a dashed line of
// slope `reference_order` through the first point; std::invalid_argument for fewer than two points
// or a value that is not positive and finite.
std::string logLogPlotSvg(const nlohmann::json& measurements);

}  // namespace dec::grader
