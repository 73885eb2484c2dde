// Test support for issue 17 (MSAA and shadows): scenes made for each feature, built through
// the public API so that the soft-vs-gl, golden and unit tests all draw the same thing.
#pragma once

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

namespace phong::testing {

// A 10-unit cube resting on a 60-unit plane (its base touches the plane at y = 0), plain
// materials, seen from above and to the side; the sun shines from (−0.7, 1, 0.6), so that the cube's shadow falls to
// its right.
Scene cubeOnPlaneUnderSun();
// The same under a spot light above and beside the cube, its cone 25°..35°.
Scene cubeOnPlaneUnderSpot();
// The chapter's teapot lit from the spout's side, so that the spout shadows the body.
Scene teapotSpoutShadow();
// The plane alone under a sun 5° above its horizon: no surface of it may shadow itself.
Scene planeUnderGrazingSun();
// A fan of 96 thin triangles around the centre (shared edges inside, a silhouette outside)
// facing the camera, lit, on the dark background.
Scene thinTriangleFan();
// A tilted 24 × 24 grid of quads (1152 triangles sharing edges), unlit grey (Shading::None):
// every pixel inside it is the same colour unless an edge leaks.
Scene sharedEdgeGrid();

RenderOptions quality(int width, int height, int msaa, bool shadows, Shading shading = Shading::Fragment);

} // namespace phong::testing
