#pragma once
// Per-face vectors drawn as arrows: a set of faces spread evenly over the surface (one per cell of
// a grid sized for the number of arrows wanted), and the arrows themselves, centred on the faces'
// centroids and lying in their planes.

#include <dec/Mesh.h>
#include <dec/MeshData.h>
#include <dec/viewer/Scene.h>

#include <vector>

namespace dec::viewer {

// About `count` real faces spread evenly over the surface, in increasing order, and the spacing
// between neighbouring ones (the side of the grid cells, in model units). All faces when the
// mesh has fewer than `count`.
struct FaceSample {
    std::vector<int> faces;
    double spacing = 0.0;
};
FaceSample spreadFaces(const Mesh& mesh, int count);

struct ArrowStyle {
    glm::vec3 color = colors::normals;
    // Arrow length, as a share of the spacing, of the reference magnitude; longer ones are clamped.
    double lengthShare = 0.8;
    // The magnitude drawn at full length: the 95th percentile of the sampled ones when ≤ 0, so a
    // few huge vectors do not shrink the rest. Give 1 for unit fields.
    double referenceMagnitude = 0.0;
    float width = 1.5f;
};

// Arrows for vectors[f] at the sampled faces, each centred on the face's centroid. Non-finite
// and zero vectors are skipped. Returns how many arrows were drawn.
int addFaceArrows(LineSet& lines, const Mesh& mesh, const FaceData<Vector3>& vectors, const FaceSample& sample,
                  const ArrowStyle& style);

}  // namespace dec::viewer
