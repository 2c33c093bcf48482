#pragma once
// An orbiting camera: it looks at a target point from a distance, turns about the target, moves
// the target in the view plane (pan) and changes the distance (zoom).

#include <dec/viewer/Picking.h>

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace dec::viewer {

class Camera {
public:
    // Frames the sphere (centre, radius) in a view of the given aspect ratio (width/height),
    // keeping the current orientation.
    void fit(const glm::vec3& centre, float radius, float aspect);
    // Back to the initial three-quarter view.
    void resetOrientation();

    // Turns the scene about the target: `right` about the view's vertical axis, `down` about its
    // horizontal axis (radians, positive for a mouse drag to the right / downwards).
    void orbit(float right, float down);
    // Moves the target so the scene follows a mouse drag of (dx, dy) pixels in a view `height` pixels tall.
    void pan(float dx, float dy, int height);
    // Multiplies the distance to the target by `factor` (< 1 moves closer).
    void zoom(float factor);

    glm::mat4 view() const;
    glm::mat4 projection(float aspect) const;
    glm::vec3 eye() const;
    float verticalFieldOfView() const { return fovy_; }
    float sceneRadius() const { return sceneRadius_; }

    // The ray through pixel (x, y) of a width × height view, (0, 0) being the top-left corner.
    Ray rayThroughPixel(double x, double y, int width, int height) const;

private:
    glm::vec3 target_{0.0f};
    float distance_ = 3.0f;
    glm::vec3 sceneCentre_{0.0f};  // bounding sphere of what is shown, for the clip planes
    float sceneRadius_ = 1.0f;
    float fovy_ = 0.6f;  // radians
    glm::quat rotation_ = initialRotation();

    static glm::quat initialRotation();
};

}  // namespace dec::viewer
