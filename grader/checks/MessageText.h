#pragma once
// How checks write numbers and elements into their failure messages, the same in every chapter.

#include <dec/Elements.h>
#include <dec/Types.h>

#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>

namespace dec::grader {

// x with `digits` significant digits ("0.333333", "1e-12").
inline std::string fmt(double x, int digits = 6)
{
    std::ostringstream s;
    s << std::setprecision(digits) << x;
    return s.str();
}

// "a + bi", or just "a" when the imaginary part is zero.
inline std::string fmt(Complex z)
{
    if (z.imag() == 0.0) return fmt(z.real());
    return fmt(z.real()) + (z.imag() < 0 ? " - " : " + ") + fmt(std::abs(z.imag())) + "i";
}

// "(x, y, z)" with four significant digits each.
inline std::string fmt(const Vector3& v)
{
    return "(" + fmt(v.x(), 4) + ", " + fmt(v.y(), 4) + ", " + fmt(v.z(), 4) + ")";
}

// "edge 12 (vertex 3 -> 7)", the direction of its first halfedge.
inline std::string edgeName(Edge e)
{
    const HalfEdge h = e.halfedge();
    return "edge " + std::to_string(e.index()) + " (vertex " + std::to_string(h.vertex().index()) + " -> " +
           std::to_string(h.tipVertex().index()) + ")";
}

}  // namespace dec::grader
