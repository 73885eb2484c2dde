#include "scenes.hpp"

#include "scene/assets.hpp"

#include <memory>

namespace phong::testing {

Scene builtinScene(const std::string& name) {
    Scene scene;
    scene.objects = loadMesh("builtin:" + name);
    return scene;
}

Scene chapterScene() { return builtinScene("teapot"); }

Scene fileScene(const std::string& path, float aspect) {
    Scene scene;
    scene.objects = loadMesh(path);
    scene.camera = frameBounds(bounds(scene.objects), 60.0f, aspect);
    return scene;
}

Renderer& glRenderer() {
    static std::unique_ptr<Renderer> renderer = makeGlRenderer();
    return *renderer;
}

Renderer& softRenderer() {
    static std::unique_ptr<Renderer> renderer = makeSoftRenderer();
    return *renderer;
}

std::shared_ptr<const Texture> quadrantTexture(int size) {
    Image image(size, size);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            bool right = x >= size / 2, bottom = y >= size / 2;
            std::uint8_t* p = image.at(x, y);
            p[0] = (!bottom && !right) || (bottom && right) ? 255 : 0;
            p[1] = (!bottom && right) || (bottom && right) ? 255 : 0;
            p[2] = bottom ? 255 : 0;
            p[3] = 255;
        }
    return std::make_shared<const Texture>(Texture::fromImage(std::move(image), "quadrants"));
}

} // namespace phong::testing
