// Lights, Blinn-Phong and the material maps end to end, on both back ends: each light type
// against colours computed by hand with src/shading/phong.hpp at chosen pixels of a plane seen
// from above (the pixel centre unprojected onto it), the attenuation and cone falloff curves
// along a line, eight lights = the sum of each alone, flat vs fragment, the Blinn highlight's
// width against the formulas' prediction, the specular and emissive maps' rule, and soft vs
// gl on scenes that use all of it. Expected colours allow ±1 LSB (toUnorm8 of the float).
#include "shading/phong.hpp"
#include "support/image_expect.hpp"
#include "support/scenes.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace phong::testing {
namespace {

using shading::SurfaceColours;

struct Backend {
    const char* name;
    Renderer& (*renderer)();
};
constexpr Backend kBackends[] = {{"gl", glRenderer}, {"soft", softRenderer}};

constexpr int kSide = 64;      // the plane's images are kSide × kSide
constexpr float kHalf = 20.0f; // the plane spans [−kHalf, kHalf]² at y = 0

RenderOptions square(int side, Shading shading = Shading::Fragment, SpecularModel spec = SpecularModel::Phong) {
    RenderOptions o;
    o.width = o.height = side;
    o.shading = shading;
    o.specular = spec;
    return o;
}

// The plane y = 0 as two counter-clockwise triangles (a,b,c), (a,c,d) seen from +y.
const glm::vec3 kCorners[4] = {{-kHalf, 0, kHalf}, {kHalf, 0, kHalf}, {kHalf, 0, -kHalf}, {-kHalf, 0, -kHalf}};

Scene topView(std::vector<Light> lights) {
    auto plane = std::make_shared<Mesh>();
    plane->positions.assign(std::begin(kCorners), std::end(kCorners));
    plane->normals.assign(4, glm::vec3(0, 1, 0));
    plane->uvs = {{0, 1}, {1, 1}, {1, 0}, {0, 0}};
    plane->indices = {0, 1, 2, 0, 2, 3};
    plane->name = "lights test plane";
    Scene s;
    s.camera.eye = {0, 40, 0};
    s.camera.up = {0, 0, -1};
    s.camera.near = 1.0f;
    s.camera.far = 100.0f;
    s.background = {0, 0, 0, 1}; // black, so that images of single lights add up
    s.lights = std::move(lights);
    Object o;
    o.mesh = plane;
    o.material.diffuse = {0.8f, 0.6f, 0.4f};
    o.material.specular = glm::vec3(0.5f);
    o.material.shininess = 10.0f;
    s.objects.push_back(o);
    return s;
}

SurfaceColours coloursOf(const Material& m, bool blinn = false) {
    return {m.diffuse, m.specular, m.ambient, m.emissive, m.shininess, blinn};
}

// The ray through the centre of pixel (x, y) (row 0 = top), from the near to the far plane.
struct Ray {
    glm::dvec3 origin, direction;
};

Ray pixelRay(const Camera& camera, int x, int y, int w, int h) {
    glm::dmat4 inv = glm::inverse(glm::dmat4(camera.projection(float(w) / float(h))) * glm::dmat4(camera.view()));
    double nx = (x + 0.5) / w * 2.0 - 1.0, ny = 1.0 - (y + 0.5) / h * 2.0;
    auto at = [&](double z) {
        glm::dvec4 p = inv * glm::dvec4(nx, ny, z, 1.0);
        return glm::dvec3(p) / p.w;
    };
    glm::dvec3 a = at(-1.0);
    return {a, glm::normalize(at(1.0) - a)};
}

glm::vec3 onPlane(const Camera& camera, int x, int y) {
    Ray r = pixelRay(camera, x, y, kSide, kSide);
    return glm::vec3(r.origin - r.direction * (r.origin.y / r.direction.y));
}

// v as the pipeline makes it: normalize(eye − corner) per vertex, interpolated over the
// triangle holding p (affine in world space on a plane), re-normalized.
glm::vec3 viewOnPlane(glm::vec3 eye, glm::vec3 p) {
    glm::vec3 a = kCorners[0], b = p.x + p.z >= 0.0f ? kCorners[1] : kCorners[2];
    glm::vec3 c = p.x + p.z >= 0.0f ? kCorners[2] : kCorners[3];
    auto cross2 = [](glm::vec3 u, glm::vec3 w) { return u.x * w.z - u.z * w.x; };
    float area = cross2(b - a, c - a), wb = cross2(p - a, c - a) / area, wc = cross2(b - a, p - a) / area;
    return glm::normalize((1 - wb - wc) * glm::normalize(eye - a) + wb * glm::normalize(eye - b) +
                          wc * glm::normalize(eye - c));
}

// The colour phong.hpp gives pixel (x, y) of topView(lights).
glm::vec3 expectedOnPlane(const Scene& s, int x, int y, const SurfaceColours& m) {
    glm::vec3 p = onPlane(s.camera, x, y);
    return shading::phongTerms({0, 1, 0}, viewOnPlane(s.camera.eye, p), p, m, s.lights).colour();
}

::testing::AssertionResult pixelIs(const Image& image, int x, int y, glm::vec3 colour, int lsb = 1) {
    const std::uint8_t* p = image.at(x, y);
    for (int c = 0; c < 3; ++c)
        if (std::abs(int(p[c]) - int(shading::toUnorm8(colour[c]))) > lsb || p[3] != 255)
            return ::testing::AssertionFailure()
                   << "pixel (" << x << "," << y << ") channel " << c << ": got " << int(p[c]) << " alpha " << int(p[3])
                   << ", expected " << int(shading::toUnorm8(colour[c])) << " (" << colour[c] << ")";
    return ::testing::AssertionSuccess();
}

Light spotLight(glm::vec3 pos, glm::vec3 dir, float innerDeg, float outerDeg) {
    Light l;
    l.type = LightType::Spot;
    l.position = pos;
    l.spotDirection = dir;
    l.cosInner = std::cos(glm::radians(innerDeg));
    l.cosOuter = std::cos(glm::radians(outerDeg));
    return l;
}

Light pointLight(glm::vec3 pos, glm::vec3 atten) {
    Light l;
    l.type = LightType::Point;
    l.position = pos;
    l.attenuation = atten;
    return l;
}

TEST(Lights, EachTypeMatchesHandComputedColours) {
    Light sun;
    sun.direction = {0.3f, 1.0f, 0.2f};
    sun.diffuse = {0.7f, 0.8f, 0.9f};
    Light point = pointLight({5, 8, -3}, {1.0f, 0.02f, 0.001f});
    Light spot = spotLight({-4, 15, 4}, {0.1f, -1, 0}, 15.0f, 25.0f);
    spot.diffuse = glm::vec3(1.2f);
    for (const Light& light : {sun, point, spot}) {
        Scene s = topView({light});
        for (const Backend& b : kBackends) {
            Image image = b.renderer().render(s, square(kSide));
            for (int y = 6; y < kSide; y += 13)
                for (int x = 6; x < kSide; x += 13)
                    EXPECT_TRUE(pixelIs(image, x, y, expectedOnPlane(s, x, y, coloursOf(s.objects[0].material))))
                        << b.name << ", light type " << int(light.type);
        }
    }
}

// Diffuse only, white, no ambient: a pixel is n·l · sd · attenuation(d) · cone.
Scene diffuseOnly(Light light) {
    light.ambient = glm::vec3(0.0f);
    Scene s = topView({light});
    s.objects[0].material.diffuse = glm::vec3(1.0f);
    s.objects[0].material.specular = glm::vec3(0.0f);
    return s;
}

TEST(Lights, PointLightFollowsItsAttenuationCurveAlongALine) {
    Light point = pointLight({0, 10, 0}, {1.0f, 0.05f, 0.002f});
    point.diffuse = glm::vec3(1.5f);
    Scene s = diffuseOnly(point);
    for (const Backend& b : kBackends) {
        Image image = b.renderer().render(s, square(kSide));
        for (int x = 4; x < kSide - 4; ++x) {
            glm::vec3 p = onPlane(s.camera, x, kSide / 2);
            float d = glm::length(point.position - p);
            float nl = point.position.y / d; // n = +y
            float curve = 1.0f / (1.0f + 0.05f * d + 0.002f * d * d);
            ASSERT_TRUE(pixelIs(image, x, kSide / 2, glm::vec3(1.5f * nl * curve))) << b.name << " at d = " << d;
            if (x == 4) {
                EXPECT_GT(shading::toUnorm8(1.5f * nl) - image.at(x, kSide / 2)[0], 60) << "attenuation matters";
            }
        }
    }
}

TEST(Lights, SpotConeFallsOffAsSmoothstepBetweenItsCosines) {
    Light spot = spotLight({0, 20, 0}, {0, -1, 0}, 10.0f, 30.0f);
    spot.diffuse = glm::vec3(1.0f);
    Scene s = diffuseOnly(spot);
    for (const Backend& b : kBackends) {
        Image image = b.renderer().render(s, square(kSide));
        int inBand = 0;
        for (int x = 2; x < kSide - 2; ++x) {
            glm::vec3 p = onPlane(s.camera, x, kSide / 2);
            glm::vec3 l = glm::normalize(spot.position - p);
            float cosAngle = glm::dot(-l, spot.spotDirection); // the angle off the spot's axis
            float cone = shading::smoothstep(spot.cosOuter, spot.cosInner, cosAngle);
            ASSERT_TRUE(pixelIs(image, x, kSide / 2, glm::vec3(l.y * cone))) << b.name; // n·l = l.y
            if (cosAngle < spot.cosOuter) {
                EXPECT_EQ(image.at(x, kSide / 2)[0], 0) << b.name << ": outside the cone";
            }
            inBand += cone > 0.05f && cone < 0.95f;
        }
        EXPECT_GT(inBand, 10) << "the line should cross the smooth edge";
    }
}

// Two directional, three point and three spot lights, dim enough that their sum never clamps.
std::vector<Light> eightDimLights() {
    std::vector<Light> lights;
    for (glm::vec3 d : {glm::vec3(1, 1, 1), glm::vec3(-1, 0.5f, 0.2f)}) {
        Light l;
        l.direction = d;
        lights.push_back(l);
    }
    for (glm::vec3 p : {glm::vec3(20, 10, 0), glm::vec3(0, 25, 20), glm::vec3(-15, 5, 15)})
        lights.push_back(pointLight(p, {1, 0, 0}));
    for (glm::vec3 p : {glm::vec3(0, 40, 0), glm::vec3(30, 30, 30), glm::vec3(-20, 10, 30)})
        lights.push_back(spotLight(p, -p, 5.0f, 20.0f));
    for (std::size_t i = 0; i < lights.size(); ++i) {
        lights[i].diffuse = glm::vec3(0.06f + 0.01f * float(i % 3), 0.07f, 0.08f - 0.01f * float(i % 2));
        lights[i].specular = glm::vec3(0.04f);
        lights[i].ambient = glm::vec3(0.01f);
    }
    return lights;
}

TEST(Lights, EightLightsSumInFloatBeforeQuantization) {
    std::vector<Light> lights = eightDimLights();
    SurfaceColours m{{0.9f, 0.7f, 0.5f}, glm::vec3(0.8f), glm::vec3(0.3f), {0.05f, 0.0f, 0.1f}, 7.0f};
    for (int i = 0; i < 50; ++i) {
        float a = 0.37f * float(i), z = std::sin(1.3f * float(i));
        glm::vec3 n = glm::normalize(glm::vec3(std::cos(a), z, std::sin(a)));
        glm::vec3 p = 12.0f * n, v = glm::normalize(glm::vec3(30) - p);
        glm::vec3 sum = m.me; // emissive once, however many lights
        for (const Light& light : lights) sum += shading::phongTerms(n, v, p, m, {&light, 1}).colour() - m.me;
        glm::vec3 all = shading::phongTerms(n, v, p, m, lights).colour();
        for (int c = 0; c < 3; ++c) EXPECT_NEAR(all[c], sum[c], 1e-5f) << "sample " << i;
    }
}

TEST(Lights, EightLightsRenderAsTheSumOfEachAlone) {
    Scene s = builtinScene("sphere");
    s.background = {0, 0, 0, 1};
    std::vector<Light> lights = eightDimLights();
    for (const Backend& b : kBackends) {
        s.lights = lights;
        Image all = b.renderer().render(s, square(kSide));
        std::vector<int> sum(all.pixels.size(), 0);
        for (const Light& light : lights) {
            s.lights = {light};
            Image alone = b.renderer().render(s, square(kSide));
            for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += alone.pixels[i];
        }
        int worst = 0, brightest = 0;
        for (std::size_t i = 0; i < sum.size(); ++i)
            if (i % 4 != 3) {
                worst = std::max(worst, std::abs(sum[i] - int(all.pixels[i])));
                brightest = std::max(brightest, int(all.pixels[i]));
            }
        EXPECT_LE(worst, 8) << b.name << ": eight roundings of half an LSB at most";
        EXPECT_LT(brightest, 255) << b.name << ": nothing may clamp, or the sum means nothing";
        EXPECT_GT(brightest, 50) << b.name;
    }
}

int differingPixels(const Image& a, const Image& b, int lsb) {
    int count = 0;
    for (std::size_t i = 0; i < a.pixels.size(); i += 4)
        for (std::size_t c = 0; c < 3; ++c)
            if (std::abs(int(a.pixels[i + c]) - int(b.pixels[i + c])) > lsb) {
                ++count;
                break;
            }
    return count;
}

TEST(ShadingModes, FlatEqualsFragmentOnAPlaneAndDiffersOnASphere) {
    Scene plane = topView({pointLight({3, 12, -2}, {1, 0.01f, 0})});
    Scene sphere = builtinScene("sphere:8"); // 8 rings: facets a few pixels wide
    sphere.background = {0, 0, 0, 1};
    for (const Backend& b : kBackends) {
        Renderer& r = b.renderer();
        EXPECT_EQ(differingPixels(r.render(plane, square(kSide, Shading::Flat)), r.render(plane, square(kSide)), 1), 0)
            << b.name;
        Image smooth = r.render(sphere, square(kSide));
        int covered = differingPixels(smooth, Image(kSide, kSide), 0); // not black
        int differ = differingPixels(r.render(sphere, square(kSide, Shading::Flat)), smooth, 2);
        EXPECT_GT(differ, covered / 3) << b.name << ": facets should show on a sphere";
    }
}

// A specular-only sphere (md = 0, no ambient) under a sun behind the eye: pixels whose red
// is above half, against the count the formulas predict on the exact sphere.
struct Highlight {
    int measured = 0, predicted = 0;
};

Highlight highlight(Renderer& r, SpecularModel model) {
    constexpr int side = 128;
    constexpr float sh = 20.0f;
    Scene s = builtinScene("sphere");
    s.lights[0].ambient = glm::vec3(0.0f);
    s.objects[0].material.diffuse = glm::vec3(0.0f);
    s.objects[0].material.shininess = sh;
    Image image = r.render(s, square(side, Shading::Fragment, model));
    Highlight h;
    glm::vec3 l = glm::normalize(s.lights[0].direction);
    for (int y = 0; y < side; ++y)
        for (int x = 0; x < side; ++x) {
            h.measured += image.at(x, y)[0] > 128;
            Ray ray = pixelRay(s.camera, x, y, side, side);
            double half = glm::dot(ray.origin, ray.direction), c = glm::dot(ray.origin, ray.origin) - 144.0;
            if (half * half - c < 0.0) continue; // misses the sphere of radius 12
            glm::vec3 p(ray.origin - (half + std::sqrt(half * half - c)) * ray.direction);
            glm::vec3 n = glm::normalize(p), v = glm::normalize(s.camera.eye - p);
            float f = model == SpecularModel::Blinn ? shading::blinnFactor(n, l, v, sh)
                                                    : shading::specularFactor(n, l, v, sh);
            h.predicted += f > 128.5f / 255.0f;
        }
    return h;
}

TEST(ShadingModes, BlinnHighlightIsWiderThanPhongsAsTheFormulasPredict) {
    for (const Backend& b : kBackends) {
        Highlight phong = highlight(b.renderer(), SpecularModel::Phong);
        Highlight blinn = highlight(b.renderer(), SpecularModel::Blinn);
        // n·h = cos(θ/2) where r·v = cos θ: about twice the angle, about four times the area.
        EXPECT_GT(blinn.measured, 3 * phong.measured) << b.name;
        for (Highlight h : {phong, blinn})
            EXPECT_NEAR(h.measured, h.predicted, 0.1 * h.predicted + 3) << b.name << " (the mesh is tessellated)";
    }
}

std::shared_ptr<const Texture> solid(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    Image image(4, 4);
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        const std::uint8_t texel[4] = {r, g, b, 255};
        std::copy(texel, texel + 4, &image.pixels[i]);
    }
    return std::make_shared<const Texture>(Texture::fromImage(std::move(image), "solid"));
}

TEST(Maps, SpecularAndEmissiveMapsScaleTheirFactorsInFragmentAndFlatShading) {
    Light sun;
    sun.direction = {0.2f, 1.0f, -0.3f};
    Scene s = topView({sun});
    Material& m = s.objects[0].material;
    m.specular = {0.9f, 0.8f, 0.7f};
    m.emissive = {0.5f, 0.4f, 0.3f};
    m.specularMap = solid(100, 0, 255); // ms reads red alone
    m.emissiveMap = solid(40, 80, 120);
    SurfaceColours expected = coloursOf(m);
    expected.ms = (100.0f / 255.0f) * m.specular;
    expected.me = glm::vec3(40, 80, 120) / 255.0f * m.emissive;
    for (const Backend& b : kBackends)
        for (Shading mode : {Shading::Fragment, Shading::Flat}) {
            Image image = b.renderer().render(s, square(kSide, mode));
            for (int y = 6; y < kSide; y += 13)
                for (int x = 6; x < kSide; x += 13)
                    EXPECT_TRUE(pixelIs(image, x, y, expectedOnPlane(s, x, y, expected))) << b.name << " " << int(mode);
        }
}

TEST(Maps, VertexShadingIgnoresThemAndNoneShadingIsMdAlone) {
    Scene withMaps = topView({Light{}});
    withMaps.objects[0].material.emissive = glm::vec3(0.2f);
    withMaps.objects[0].material.specularMap = solid(30, 30, 30);
    withMaps.objects[0].material.emissiveMap = solid(0, 255, 0);
    Scene without = withMaps;
    without.objects[0].material.specularMap = nullptr;
    without.objects[0].material.emissiveMap = nullptr;
    for (const Backend& b : kBackends) {
        Renderer& r = b.renderer();
        for (Shading mode : {Shading::Vertex, Shading::None})
            EXPECT_EQ(
                differingPixels(r.render(withMaps, square(kSide, mode)), r.render(without, square(kSide, mode)), 0), 0)
                << b.name << " " << int(mode);
        EXPECT_GT(differingPixels(r.render(withMaps, square(kSide)), r.render(without, square(kSide)), 2), 100)
            << b.name;
        EXPECT_TRUE(pixelIs(r.render(withMaps, square(kSide, Shading::None)), 32, 32, {0.8f, 0.6f, 0.4f})) << b.name;
    }
}

// A grey specular map with detail at several scales (so that its own mip chain matters).
std::shared_ptr<const Texture> greyRings() {
    Image image(64, 64);
    for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
            std::uint8_t* p = image.at(x, y);
            p[0] = p[1] = p[2] =
                std::uint8_t(128 + 127 * std::sin(0.05f * float((x - 20) * (x - 20) + (y - 40) * (y - 40))));
            p[3] = 255;
        }
    return std::make_shared<const Texture>(Texture::fromImage(std::move(image), "grey rings"));
}

Scene everyFeature(const std::string& mesh) {
    Scene s = builtinScene(mesh);
    Light sun;
    sun.direction = {-1, 2, 0.5f};
    sun.diffuse = {0.5f, 0.5f, 0.6f};
    Light point = pointLight({20, 15, 10}, {1, 0.01f, 0.0005f});
    point.diffuse = {0.8f, 0.6f, 0.3f};
    Light spot = spotLight({0, 35, 0}, {0.1f, -1, 0.05f}, 8.0f, 18.0f);
    s.lights = {sun, point, spot};
    for (Object& o : s.objects) {
        o.material.shininess = 25.0f;
        o.material.emissive = {0.3f, 0.2f, 0.1f};
        o.material.specularMap = greyRings();
        o.material.emissiveMap = quadrantTexture(32);
    }
    return s;
}

void expectBackendsAgree(const Scene& scene, const RenderOptions& options, const std::string& name) {
    Image gl = glRenderer().render(scene, options);
    Image soft = softRenderer().render(scene, options);
    EXPECT_TRUE(imagesMatch(soft, gl, Tolerance{}, "lights-soft-vs-gl-" + name));
}

TEST(LightsBackendsAgree, ThreeLightTypesBlinnAndMapsInEveryShadingMode) {
    const char* names[] = {"fragment", "vertex", "none", "flat"};
    for (int mode = 0; mode < 4; ++mode)
        for (SpecularModel model : {SpecularModel::Phong, SpecularModel::Blinn}) {
            std::string name = std::string("teapot-") + names[mode] + (model == SpecularModel::Blinn ? "-blinn" : "");
            expectBackendsAgree(everyFeature("teapot"), square(160, Shading(mode), model), name);
        }
}

TEST(LightsBackendsAgree, CullingAndTwoSidedWithEveryFeature) {
    RenderOptions back = square(128, Shading::Fragment, SpecularModel::Blinn);
    back.cull = Cull::Back;
    expectBackendsAgree(everyFeature("teapot"), back, "teapot-cull-back");
    RenderOptions front = square(128, Shading::Flat, SpecularModel::Blinn);
    front.cull = Cull::Front;
    front.twoSided = true;
    expectBackendsAgree(everyFeature("teapot"), front, "teapot-cull-front-two-sided");
    Scene below = everyFeature("plane"); // seen from underneath: only two-sided lights it
    below.camera.eye = {10, -30, 20};
    below.lights[2] = spotLight({0, -25, 0}, {0, 1, 0}, 10.0f, 25.0f);
    for (Shading mode : {Shading::Fragment, Shading::Vertex}) {
        RenderOptions o = square(128, mode);
        o.twoSided = true;
        expectBackendsAgree(
            below, o, std::string("plane-from-below-two-sided-") + (mode == Shading::Vertex ? "vertex" : "fragment"));
    }
}

} // namespace
} // namespace phong::testing
