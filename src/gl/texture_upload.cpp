// Texture upload (see texture_upload.hpp). Rows go up in the order Image stores them, so
// texture row 0 (t = 0) is the image's top row, as mesh.hpp's uv convention says.
#include "gl/texture_upload.hpp"

#include "gl/gl_error.hpp"

#include <phong/error.hpp>

#include <algorithm>
#include <string>
#include <utility>

namespace phong::gl {

namespace {

void checkLevels(const Texture& texture) {
    std::string what = "gl: texture '" + texture.name + "': ";
    if (texture.levels.empty()) throw backendError(what + "has no levels");
    GLint maxSize = 0;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxSize);
    if (texture.width() > maxSize || texture.height() > maxSize)
        throw backendError(what + std::to_string(texture.width()) + "x" + std::to_string(texture.height()) +
                           " is larger than GL_MAX_TEXTURE_SIZE " + std::to_string(maxSize));
    for (std::size_t k = 0; k < texture.levels.size(); ++k) {
        const Image& level = texture.levels[k];
        int w = k == 0 ? level.width : std::max(1, texture.levels[k - 1].width / 2);
        int h = k == 0 ? level.height : std::max(1, texture.levels[k - 1].height / 2);
        if (level.width < 1 || level.height < 1 || level.width != w || level.height != h ||
            level.pixels.size() != std::size_t(w) * std::size_t(h) * 4)
            throw backendError(what + "level " + std::to_string(k) + " is " + std::to_string(level.width) + "x" +
                               std::to_string(level.height) + " with " + std::to_string(level.pixels.size()) +
                               " bytes; expected " + std::to_string(w) + "x" + std::to_string(h) + " RGBA8");
    }
}

GLint minFilter(Filter filter) {
    switch (filter) {
    case Filter::Trilinear:
        return GL_LINEAR_MIPMAP_LINEAR;
    case Filter::Bilinear:
        return GL_LINEAR;
    case Filter::Nearest:
        return GL_NEAREST;
    }
    return GL_LINEAR_MIPMAP_LINEAR;
}

GLint magFilter(Filter filter) { return filter == Filter::Nearest ? GL_NEAREST : GL_LINEAR; }

GLint wrapMode(Wrap wrap) { return wrap == Wrap::ClampToEdge ? GL_CLAMP_TO_EDGE : GL_REPEAT; }

} // namespace

GpuTexture::~GpuTexture() {
    if (name_) glDeleteTextures(1, &name_);
}

GpuTexture::GpuTexture(GpuTexture&& other) noexcept : name_(std::exchange(other.name_, 0)) {}

GpuTexture& GpuTexture::operator=(GpuTexture&& other) noexcept {
    if (this != &other) {
        if (name_) glDeleteTextures(1, &name_);
        name_ = std::exchange(other.name_, 0);
    }
    return *this;
}

void GpuTexture::bind(GLuint unit) const {
    glActiveTexture(GL_TEXTURE0 + unit);
    glBindTexture(GL_TEXTURE_2D, name_);
}

GpuTexture uploadTexture(const Texture& texture) {
    checkLevels(texture);
    GpuTexture out;
    glGenTextures(1, &out.name_);
    glBindTexture(GL_TEXTURE_2D, out.name_);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1); // rows of odd-sized levels are not 4-byte aligned
    for (std::size_t k = 0; k < texture.levels.size(); ++k) {
        const Image& level = texture.levels[k];
        glTexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGBA8, level.width, level.height, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                     level.pixels.data());
    }
    // A chain that stops before 1x1 is still complete: GL samples only the levels given.
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_BASE_LEVEL, 0);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, GLint(texture.levels.size() - 1));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, minFilter(texture.filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, magFilter(texture.filter));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, wrapMode(texture.wrap));
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, wrapMode(texture.wrap));
    glBindTexture(GL_TEXTURE_2D, 0);
    checkGl("uploading texture '" + texture.name + "'");
    return out;
}

} // namespace phong::gl
