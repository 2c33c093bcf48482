#include <grader/Plot.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dec::grader {

nlohmann::json convergenceMeasurements(const std::string& title, const std::string& xLabel, const std::string& yLabel,
                                       double referenceOrder, const std::vector<std::string>& labels,
                                       const std::vector<double>& x, const std::vector<double>& y)
{
    nlohmann::json points = nlohmann::json::array();
    for (std::size_t k = 0; k < x.size() && k < y.size(); ++k)
        points.push_back({{"label", k < labels.size() ? labels[k] : ""}, {"x", x[k]}, {"y", y[k]}});
    return {{"title", title}, {"x_label", xLabel}, {"y_label", yLabel}, {"reference_order", referenceOrder}, {"points", points}};
}

namespace {

constexpr double kWidth = 600, kHeight = 420;
constexpr double kLeft = 90, kRight = 30, kTop = 56, kBottom = 62;

std::string escape(const std::string& s)
{
    std::string out;
    for (char c : s) {
        if (c == '<') out += "&lt;";
        else if (c == '>') out += "&gt;";
        else if (c == '&') out += "&amp;";
        else if (c == '"') out += "&quot;";
        else out += c;
    }
    return out;
}

std::string num(double v)
{
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << v;
    return s.str();
}

// A log10 axis: padded around the data, mapped to [from, to] in pixels.
struct LogAxis {
    double lo, hi, from, to;
    LogAxis(double minValue, double maxValue, double from, double to) : from(from), to(to)
    {
        lo = std::log10(minValue), hi = std::log10(maxValue);
        const double pad = 0.08 * std::max(hi - lo, 0.5);
        lo -= pad, hi += pad;
    }
    double operator()(double value) const { return from + (std::log10(value) - lo) / (hi - lo) * (to - from); }
    bool contains(double value) const { return std::log10(value) >= lo - 1e-12 && std::log10(value) <= hi + 1e-12; }
    // Tick values: 1, 2, 5 times powers of ten when the axis spans under two decades, else decades.
    std::vector<std::pair<double, bool>> ticks() const
    {
        std::vector<std::pair<double, bool>> out;  // value, labelled
        const bool fine = hi - lo < 2.0;
        for (int e = static_cast<int>(std::floor(lo)); e <= static_cast<int>(std::ceil(hi)); ++e)
            for (int m = 1; m <= 9; ++m) {
                const double v = m * std::pow(10.0, e);
                if (contains(v)) out.push_back({v, m == 1 || (fine && (m == 2 || m == 5))});
            }
        return out;
    }
};

// "2×10⁻³"-style tick label as SVG text content: mantissa and a superscript exponent.
std::string tickLabel(double v)
{
    const int e = static_cast<int>(std::floor(std::log10(v) + 1e-9));
    const int m = static_cast<int>(std::lround(v / std::pow(10.0, e)));
    if (e >= -2 && e <= 3) {
        std::ostringstream s;
        s << std::setprecision(6) << m * std::pow(10.0, e);
        return s.str();
    }
    return (m == 1 ? std::string() : std::to_string(m) + "×") + "10<tspan dy=\"-6\" font-size=\"10\">" + std::to_string(e) +
           "</tspan>";
}

}  // namespace

std::string logLogPlotSvg(const nlohmann::json& measurements)
{
    const nlohmann::json& points = measurements.at("points");
    if (!points.is_array() || points.size() < 2) throw std::invalid_argument("a log-log plot needs at least two points");
    std::vector<double> x, y;
    std::vector<std::string> labels;
    for (const nlohmann::json& p : points) {
        const double px = p.at("x").get<double>(), py = p.at("y").get<double>();
        if (!(px > 0 && py > 0 && std::isfinite(px) && std::isfinite(py)))
            throw std::invalid_argument("a log-log plot needs positive finite values, got (" + std::to_string(px) + ", " +
                                        std::to_string(py) + ")");
        x.push_back(px), y.push_back(py), labels.push_back(p.value("label", ""));
    }
    const double order = measurements.value("reference_order", 0.0);
    const LogAxis ax(*std::min_element(x.begin(), x.end()), *std::max_element(x.begin(), x.end()), kLeft, kWidth - kRight);
    const LogAxis ay(*std::min_element(y.begin(), y.end()), *std::max_element(y.begin(), y.end()), kHeight - kBottom, kTop);

    std::ostringstream svg;
    svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight << "\" viewBox=\"0 0 "
        << kWidth << ' ' << kHeight << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
        << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
        << "<defs><clipPath id=\"area\"><rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kWidth - kLeft - kRight
        << "\" height=\"" << kHeight - kTop - kBottom << "\"/></clipPath></defs>\n"
        << "<text x=\"" << kWidth / 2 << "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\">"
        << escape(measurements.value("title", "")) << "</text>\n";
    // Grid and ticks.
    for (const auto& [v, labelled] : ax.ticks()) {
        const std::string px = num(ax(v));
        svg << "<line x1=\"" << px << "\" y1=\"" << kTop << "\" x2=\"" << px << "\" y2=\"" << kHeight - kBottom << "\" stroke=\""
            << (labelled ? "#ccc" : "#eee") << "\"/>\n";
        if (labelled)
            svg << "<text x=\"" << px << "\" y=\"" << kHeight - kBottom + 18 << "\" text-anchor=\"middle\">" << tickLabel(v)
                << "</text>\n";
    }
    for (const auto& [v, labelled] : ay.ticks()) {
        const std::string py = num(ay(v));
        svg << "<line x1=\"" << kLeft << "\" y1=\"" << py << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << py << "\" stroke=\""
            << (labelled ? "#ccc" : "#eee") << "\"/>\n";
        if (labelled)
            svg << "<text x=\"" << kLeft - 6 << "\" y=\"" << num(ay(v) + 4) << "\" text-anchor=\"end\">" << tickLabel(v)
                << "</text>\n";
    }
    svg << "<rect x=\"" << kLeft << "\" y=\"" << kTop << "\" width=\"" << kWidth - kLeft - kRight << "\" height=\""
        << kHeight - kTop - kBottom << "\" fill=\"none\" stroke=\"black\"/>\n"
        << "<text x=\"" << (kLeft + kWidth - kRight) / 2 << "\" y=\"" << kHeight - 16 << "\" text-anchor=\"middle\">"
        << escape(measurements.value("x_label", "")) << "</text>\n"
        << "<text transform=\"translate(20," << (kTop + kHeight - kBottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
        << escape(measurements.value("y_label", "")) << "</text>\n";
    // The reference slope through the first point, across the whole x range (clipped to the plot).
    if (order > 0) {
        const double xa = std::pow(10.0, ax.lo), xb = std::pow(10.0, ax.hi);
        const double ya = y[0] * std::pow(xa / x[0], order), yb = y[0] * std::pow(xb / x[0], order);
        svg << "<line clip-path=\"url(#area)\" x1=\"" << num(ax(xa)) << "\" y1=\"" << num(ay(ya)) << "\" x2=\"" << num(ax(xb))
            << "\" y2=\"" << num(ay(yb)) << "\" stroke=\"#888\" stroke-dasharray=\"6 4\"/>\n";
    }
    // The measurements.
    svg << "<polyline fill=\"none\" stroke=\"#1f5fbf\" stroke-width=\"2\" points=\"";
    for (std::size_t k = 0; k < x.size(); ++k) svg << (k ? " " : "") << num(ax(x[k])) << ',' << num(ay(y[k]));
    svg << "\"/>\n";
    for (std::size_t k = 0; k < x.size(); ++k) {
        svg << "<circle cx=\"" << num(ax(x[k])) << "\" cy=\"" << num(ay(y[k])) << "\" r=\"4\" fill=\"#1f5fbf\"/>\n";
        if (!labels[k].empty())
            svg << "<text x=\"" << num(ax(x[k]) + 7) << "\" y=\"" << num(ay(y[k]) + 14) << "\" font-size=\"10\" fill=\"#444\">"
                << escape(labels[k]) << "</text>\n";
    }
    // Legend, top left inside the plot.
    const double lx = kLeft + 12, ly = kTop + 16;
    svg << "<line x1=\"" << lx << "\" y1=\"" << ly << "\" x2=\"" << lx + 24 << "\" y2=\"" << ly
        << "\" stroke=\"#1f5fbf\" stroke-width=\"2\"/><text x=\"" << lx + 30 << "\" y=\"" << ly + 4 << "\">measured</text>\n";
    if (order > 0)
        svg << "<line x1=\"" << lx << "\" y1=\"" << ly + 18 << "\" x2=\"" << lx + 24 << "\" y2=\"" << ly + 18
            << "\" stroke=\"#888\" stroke-dasharray=\"6 4\"/><text x=\"" << lx + 30 << "\" y=\"" << ly + 22 << "\">slope "
            << order << "</text>\n";
    svg << "</svg>\n";
    return svg.str();
}

}  // namespace dec::grader
