#pragma once
// Finding what lies under the mouse: the nearest surface point hit by a ray from the camera.

#include <dec/Mesh.h>

namespace dec::viewer {

struct Ray {
    Vector3 origin;
    Vector3 direction;  // unit length
};

struct SurfacePick {
    bool hit = false;
    int face = -1;          // the triangle hit
    int vertex = -1;        // the corner of that triangle nearest to the hit point
    Vector3 point = Vector3::Zero();
    Vector3 barycentric = Vector3::Zero();  // weights of the face's vertices in Face::vertices() order
    double distance = 0.0;  // along the ray
};

// The first triangle the ray hits (either side), found by testing every face.
SurfacePick pickSurface(const Mesh& mesh, const Ray& ray);

}  // namespace dec::viewer
