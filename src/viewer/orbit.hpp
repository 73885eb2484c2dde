// Camera controls of the viewer: consumes pointer drags, scroll steps and elapsed time;
// produces a new phong::Camera (eye, at, up) — an arcball orbit about `at`, a dolly along
// the view direction, a pan of eye and at together, and the chapter sample's spin.
#pragma once

#include <phong/camera.hpp>

#include <glm/glm.hpp>

namespace phong::viewer {

// The chapter's sample turns the teapot 60° per second about the up axis.
inline constexpr float kSpinDegreesPerSecond = 60.0f;

// Pointer positions are in normalized window coordinates: x, y in [-1, 1], y up.
// Shoemake's arcball: the drag from p0 to p1 rotates the scene as if a sphere under the
// pointer were turned with it, so the camera turns the opposite way about `at`.
void arcball(Camera& camera, glm::vec2 p0, glm::vec2 p1);

// Scroll `steps` (positive = towards the scene) moves the eye towards `at` by 10% per step;
// it never passes the near plane's distance, so the object cannot be flown through, and
// zooming out stops at half the far plane's distance, so the object cannot vanish behind it.
void dolly(Camera& camera, float steps);

// Drags eye and at together in the view plane so the point under the pointer follows it.
void pan(Camera& camera, glm::vec2 p0, glm::vec2 p1, float aspect);

// Orbits the eye about the up axis through `at` by `seconds` × kSpinDegreesPerSecond.
void spin(Camera& camera, float seconds);

} // namespace phong::viewer
