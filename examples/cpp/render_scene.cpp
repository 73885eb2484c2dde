// A C++ program on the installed library: load a mesh, set up two lights, render with the back
// end asked for and write the PNG.
//
//   render_scene MESH soft|gl|auto OUT.png [WxH]
//
// The image equals `phong render MESH --backend B --size WxH --light directional:dir=1,1,1
// --light point:pos=0,40,20:color=1,0.6,0.3:atten=1,0,0.0005 -o OUT.png` byte for byte.
#include <phong/phong.hpp>

#include <cstdio>
#include <exception>
#include <string>

int main(int argc, char** argv) {
    if (argc < 4) {
        std::fprintf(stderr, "usage: render_scene MESH soft|gl|auto OUT.png [WxH]\n");
        return 2;
    }
    int width = 320, height = 240;
    if (argc > 4 && std::sscanf(argv[4], "%dx%d", &width, &height) != 2) {
        std::fprintf(stderr, "render_scene: bad size '%s' (expected WxH)\n", argv[4]);
        return 2;
    }
    try {
        phong::Scene scene = phong::loadScene(argv[1], float(width) / float(height));
        phong::Light sun; // the chapter's: directional from (1, 1, 1)
        phong::Light lamp;
        lamp.type = phong::LightType::Point;
        lamp.position = {0.0f, 40.0f, 20.0f};
        lamp.diffuse = lamp.specular = {1.0f, 0.6f, 0.3f};
        lamp.attenuation = {1.0f, 0.0f, 0.0005f};
        scene.lights = {sun, lamp};

        phong::RenderOptions options;
        options.width = width;
        options.height = height;
        std::unique_ptr<phong::Renderer> renderer = phong::makeRenderer(argv[2]);
        phong::Image image = renderer->render(scene, options);
        phong::writePng(image, argv[3]);
        std::printf("%s: %dx%d with %s\n", argv[3], image.width, image.height, renderer->description().c_str());
    } catch (const phong::Error& e) {
        std::fprintf(stderr, "render_scene: %s\n", e.what());
        return int(e.code());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "render_scene: %s\n", e.what());
        return 4;
    }
    return 0;
}
