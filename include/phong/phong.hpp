// The whole public API of phong in one include: scenes, loaders, renderers, per-term images.
#pragma once

#include <phong/aov.hpp>
#include <phong/backend.hpp>
#include <phong/batch.hpp>
#include <phong/camera.hpp>
#include <phong/error.hpp>
#include <phong/image.hpp>
#include <phong/light.hpp>
#include <phong/limits.hpp>
#include <phong/load.hpp>
#include <phong/material.hpp>
#include <phong/mesh.hpp>
#include <phong/renderer.hpp>
#include <phong/scene.hpp>
#include <phong/texture.hpp>
#include <phong/version.hpp>
