// Colour maps: consumes a phong::Texture (RGBA8 levels, top row first, with phong's own mip
// chain); produces a GL texture object with every level uploaded as it is (never
// glGenerateMipmap, DESIGN.md §2) and the texture's filter and wrap.
#pragma once

#include <phong/texture.hpp>

#include <GLES3/gl3.h>

namespace phong::gl {

// Owns one texture object; the context that made it must be current when it dies.
class GpuTexture {
  public:
    GpuTexture() = default;
    ~GpuTexture();
    GpuTexture(GpuTexture&& other) noexcept;
    GpuTexture& operator=(GpuTexture&& other) noexcept;
    GpuTexture(const GpuTexture&) = delete;
    GpuTexture& operator=(const GpuTexture&) = delete;

    void bind(GLuint unit) const;

  private:
    friend GpuTexture uploadTexture(const Texture& texture);
    GLuint name_ = 0;
};

// Throws backendError if the texture has no levels or a level is not the previous level
// halved (floor, min 1) or holds the wrong number of bytes.
GpuTexture uploadTexture(const Texture& texture);

} // namespace phong::gl
