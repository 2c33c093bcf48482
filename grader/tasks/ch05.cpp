// Runner task of chapter 5: the unit normal of every vertex by one method (params.method:
// equal, area, angle, mean or sphere), as a |V|×3 matrix "normals".

#include <grader/Task.h>

#include <map>
#include <stdexcept>

DEC_RUNNER_TASK("ch05.normals", [](dec::grader::TaskContext& t) {
    using Method = dec::Vector3 (dec::Vertex::*)() const;
    static const std::map<std::string, Method> methods = {
        {"equal", &dec::Vertex::normalEquallyWeighted}, {"area", &dec::Vertex::normalAreaWeighted},
        {"angle", &dec::Vertex::normalAngleWeighted},   {"mean", &dec::Vertex::normalMeanCurvature},
        {"sphere", &dec::Vertex::normalSphereInscribed}};
    const std::string name = t.params.value("method", std::string());
    const auto method = methods.find(name);
    if (method == methods.end()) throw std::invalid_argument("ch05.normals: unknown method '" + name + "'");
    dec::DenseMatrix<double> normals(t.mesh.nVertices(), 3);
    for (dec::Vertex v : t.mesh.vertices()) normals.row(v.index()) = (v.*(method->second))().transpose();
    t.out.put("normals", normals);
});
