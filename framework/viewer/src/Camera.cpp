#include <dec/viewer/Camera.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace dec::viewer {

glm::quat Camera::initialRotation()
{
    // Looking slightly down on the scene and from its right-hand side.
    return glm::angleAxis(0.40f, glm::vec3(1, 0, 0)) * glm::angleAxis(-0.55f, glm::vec3(0, 1, 0));
}

void Camera::fit(const glm::vec3& centre, float radius, float aspect)
{
    sceneCentre_ = centre;
    sceneRadius_ = std::max(radius, 1e-6f);
    target_ = sceneCentre_;
    const float horizontal = 2.0f * std::atan(std::tan(0.5f * fovy_) * std::max(aspect, 1e-3f));
    const float fov = std::min(fovy_, horizontal);
    distance_ = 1.05f * sceneRadius_ / std::sin(0.5f * fov);
}

void Camera::resetOrientation() { rotation_ = initialRotation(); }

void Camera::orbit(float right, float down)
{
    rotation_ = glm::normalize(glm::angleAxis(down, glm::vec3(1, 0, 0)) * glm::angleAxis(right, glm::vec3(0, 1, 0)) * rotation_);
}

void Camera::pan(float dx, float dy, int height)
{
    const float unitsPerPixel = 2.0f * distance_ * std::tan(0.5f * fovy_) / static_cast<float>(std::max(height, 1));
    const glm::mat3 toWorld = glm::mat3_cast(glm::inverse(rotation_));
    target_ += toWorld * glm::vec3(-dx * unitsPerPixel, dy * unitsPerPixel, 0.0f);
}

void Camera::zoom(float factor) { distance_ = std::clamp(distance_ * factor, 1e-4f * sceneRadius_, 1e3f * sceneRadius_); }

glm::mat4 Camera::view() const
{
    return glm::translate(glm::mat4(1.0f), glm::vec3(0, 0, -distance_)) * glm::mat4_cast(rotation_) *
           glm::translate(glm::mat4(1.0f), -target_);
}

glm::vec3 Camera::eye() const
{
    return target_ + glm::mat3_cast(glm::inverse(rotation_)) * glm::vec3(0, 0, distance_);
}

glm::mat4 Camera::projection(float aspect) const
{
    const float toCentre = glm::length(eye() - sceneCentre_);
    const float far = toCentre + 1.5f * sceneRadius_;
    const float near = std::max(toCentre - 1.5f * sceneRadius_, 1e-3f * far);
    return glm::perspective(fovy_, std::max(aspect, 1e-3f), near, far);
}

Ray Camera::rayThroughPixel(double x, double y, int width, int height) const
{
    const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(projection(aspect) * view()));
    const double nx = 2.0 * x / std::max(width, 1) - 1.0;
    const double ny = 1.0 - 2.0 * y / std::max(height, 1);
    glm::dvec4 nearPoint = inverse * glm::dvec4(nx, ny, -1.0, 1.0);
    glm::dvec4 farPoint = inverse * glm::dvec4(nx, ny, 1.0, 1.0);
    nearPoint /= nearPoint.w;
    farPoint /= farPoint.w;
    const glm::dvec3 d = glm::normalize(glm::dvec3(farPoint - nearPoint));
    return {Vector3(nearPoint.x, nearPoint.y, nearPoint.z), Vector3(d.x, d.y, d.z)};
}

}  // namespace dec::viewer
