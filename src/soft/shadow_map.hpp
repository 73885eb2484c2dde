// Shadow maps on the soft back end (issue 17): the depth pass of each casting light with the
// soft pipeline's own stages — vertex stage (the light's matrices, as shaders/shadow_depth.vert
// writes gl_Position), primitive assembly and clipping, setup, binning, the rasterizer's depth
// test — plus llvmpipe's polygon offset (lp_state_setup.c: lp_do_offset_tri) on every
// triangle's depth.
//
// Consumes: the scene, its prepared meshes, the render options and the thread pool.
// Produces: per light a ShadowMap (shadow_sampler.hpp) where it casts, else an empty one.
#pragma once

#include "soft/shadow_sampler.hpp"
#include "soft/thread_pool.hpp"

#include <phong/renderer.hpp>
#include <phong/scene.hpp>

#include <span>
#include <vector>

namespace phong::soft {

// glPolygonOffset(factor, units) for a DEPTH_COMPONENT24 target as llvmpipe computes it:
// units · 2 · (1 / (2^24 − 1)) (its pgon_offset_units, mrd · 2) + max(|∂z/∂x|, |∂z/∂y|) ·
// factor, the slopes from the float window coordinates of the triangle's vertices.
float polygonOffset(const glm::vec4& v0, const glm::vec4& v1, const glm::vec4& v2, float factor, float units);

// One ShadowMap per light of the scene; size 0 where the light casts none.
std::vector<ShadowMap> renderShadowMaps(const Scene& scene, std::span<const Mesh* const> meshes,
                                        const RenderOptions& options, ThreadPool& pool);

} // namespace phong::soft
