// The --light grammar (light_spec.hpp): what each key sets, its defaults, text → Light → text
// round trips, every error message exactly as a user reads it, and how --light combines with
// the single-light flags and CLI11 (one spec per occurrence, the sun first, at most 8).
#include "cli/light_spec.hpp"
#include "cli/scene_options.hpp"
#include "support/error_expect.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace phong::cli {
namespace {

using phong::testing::errorMessage;

std::string usageMessage(const std::string& text, int index = 1) {
    return errorMessage([&] { parseLightSpec(text, index); }, ExitCode::Usage);
}

void expectSameLight(const Light& a, const Light& b) {
    EXPECT_EQ(a.type, b.type);
    EXPECT_EQ(a.direction, b.direction);
    EXPECT_EQ(a.position, b.position);
    EXPECT_EQ(a.diffuse, b.diffuse);
    EXPECT_EQ(a.specular, b.specular);
    EXPECT_EQ(a.ambient, b.ambient);
    EXPECT_EQ(a.attenuation, b.attenuation);
    EXPECT_EQ(a.spotDirection, b.spotDirection);
    EXPECT_NEAR(a.cosInner, b.cosInner, 1e-6f);
    EXPECT_NEAR(a.cosOuter, b.cosOuter, 1e-6f);
}

TEST(LightSpec, EachKeySetsItsField) {
    Light point = parseLightSpec("point:pos=0,20,0:color=1,0.9,0.8:atten=1,0,0.001", 1);
    EXPECT_EQ(point.type, LightType::Point);
    EXPECT_EQ(point.position, glm::vec3(0, 20, 0));
    EXPECT_EQ(point.diffuse, glm::vec3(1, 0.9f, 0.8f));
    EXPECT_EQ(point.specular, glm::vec3(1, 0.9f, 0.8f));
    EXPECT_EQ(point.attenuation, glm::vec3(1, 0, 0.001f));
    Light spot = parseLightSpec("spot:pos=0,30,0:dir=0,-1,0:cone=20,30:ambient=0,0,0.1", 1);
    EXPECT_EQ(spot.type, LightType::Spot);
    EXPECT_EQ(spot.spotDirection, glm::vec3(0, -1, 0));
    EXPECT_FLOAT_EQ(spot.cosInner, std::cos(glm::radians(20.0f)));
    EXPECT_FLOAT_EQ(spot.cosOuter, std::cos(glm::radians(30.0f)));
    EXPECT_EQ(spot.ambient, glm::vec3(0, 0, 0.1f));
    Light sun = parseLightSpec("directional:dir=-1,2,0.5", 1);
    EXPECT_EQ(sun.direction, glm::vec3(-1, 2, 0.5f));
}

TEST(LightSpec, KeysNotGivenTakeTheSunsValuesAndTheSpotsConeIs20And30Degrees) {
    expectSameLight(parseLightSpec("directional", 1), Light{});
    Light point = parseLightSpec("point:pos=1,2,3", 1);
    EXPECT_EQ(point.diffuse, glm::vec3(0.9f));
    EXPECT_EQ(point.specular, glm::vec3(1.0f));
    EXPECT_EQ(point.ambient, glm::vec3(0.2f));
    EXPECT_EQ(point.attenuation, glm::vec3(1, 0, 0));
    Light spot = parseLightSpec("spot:pos=1,2,3:dir=0,0,-1", 1);
    EXPECT_FLOAT_EQ(spot.cosInner, std::cos(glm::radians(20.0f)));
    EXPECT_FLOAT_EQ(spot.cosOuter, std::cos(glm::radians(30.0f)));
}

TEST(LightSpec, DiffuseAndSpecularWinOverColorInAnyOrder) {
    for (const char* text :
         {"point:pos=0,0,0:color=0.5,0.5,0.5:diffuse=1,0,0", "point:pos=0,0,0:diffuse=1,0,0:color=0.5,0.5,0.5"}) {
        Light l = parseLightSpec(text, 1);
        EXPECT_EQ(l.diffuse, glm::vec3(1, 0, 0)) << text;
        EXPECT_EQ(l.specular, glm::vec3(0.5f)) << text;
    }
}

TEST(LightSpec, CanonicalTextRoundTrips) {
    for (const char* text : {
             "directional:dir=1,1,1:diffuse=0.9,0.9,0.9:specular=1,1,1:ambient=0.2,0.2,0.2",
             "point:pos=0,20,0:diffuse=1,0.9,0.8:specular=1,0.9,0.8:ambient=0,0,0:atten=1,0,0.001",
             "spot:pos=-5,30,5.5:dir=0.2,-1,-0.1:diffuse=0.3,0.6,0.9:specular=2,2,2:ambient=0.2,0.2,0.2:"
             "atten=0.5,0.01,0.0005:cone=12.5,45",
         })
        EXPECT_EQ(formatLightSpec(parseLightSpec(text, 1)), text);
}

TEST(LightSpec, AnyLightRoundTripsThroughItsText) {
    Light l;
    l.type = LightType::Spot;
    l.position = {1.0f / 3.0f, -7.25e-3f, 123456.7f};
    l.spotDirection = {0.1f, -0.7f, 0.3f};
    l.diffuse = {0.123456789f, 1.5f, 0.0f};
    l.specular = {3.0f, 1e-7f, 0.25f};
    l.ambient = {0.01f, 0.02f, 0.03f};
    l.attenuation = {1.0f, 0.1f / 3.0f, 2e-5f};
    l.cosInner = std::cos(glm::radians(17.0f));
    l.cosOuter = std::cos(glm::radians(33.3f));
    expectSameLight(parseLightSpec(formatLightSpec(l), 1), l);
    Light point = l;
    point.type = LightType::Point;
    Light back = parseLightSpec(formatLightSpec(point), 1);
    EXPECT_EQ(back.position, point.position);
    EXPECT_EQ(back.attenuation, point.attenuation);
}

TEST(LightSpec, EveryErrorNamesTheLightAndTheField) {
    EXPECT_EQ(usageMessage("spot:pos=1,2,3", 2), "--light #2 'spot:pos=1,2,3': missing dir");
    EXPECT_EQ(usageMessage("spot:pos=1,2", 2), "--light #2 'spot:pos=1,2': missing dir"); // shape before values
    EXPECT_EQ(usageMessage("point:pos=a,b,c"), "--light #1 'point:pos=a,b,c': pos: expected X,Y,Z");
    EXPECT_EQ(usageMessage("point:pos=1,2"), "--light #1 'point:pos=1,2': pos: expected X,Y,Z");
    EXPECT_EQ(usageMessage("point:color=1,1,1", 3), "--light #3 'point:color=1,1,1': missing pos");
    EXPECT_EQ(usageMessage("sun:dir=1,1,1"), "--light #1 'sun:dir=1,1,1': expected directional|point|spot, got 'sun'");
    EXPECT_EQ(usageMessage(""), "--light #1 '': expected directional|point|spot, got ''");
    EXPECT_EQ(usageMessage("point:pos"), "--light #1 'point:pos': expected key=value, got 'pos'");
    EXPECT_EQ(usageMessage("point:pos=0,0,0:"), "--light #1 'point:pos=0,0,0:': expected key=value, got ''");
    EXPECT_EQ(usageMessage("directional:pos=1,2,3"),
              "--light #1 'directional:pos=1,2,3': pos: not a key of a directional light "
              "(accepted: dir, color, diffuse, specular, ambient, shadow)");
    EXPECT_EQ(usageMessage("point:pos=0,0,0:cone=10,20"),
              "--light #1 'point:pos=0,0,0:cone=10,20': cone: not a key of a point light "
              "(accepted: pos, color, diffuse, specular, ambient, atten)");
    EXPECT_EQ(usageMessage("point:pos=0,0,0:colour=1,1,1"),
              "--light #1 'point:pos=0,0,0:colour=1,1,1': colour: not a key of a point light "
              "(accepted: pos, color, diffuse, specular, ambient, atten)");
    EXPECT_EQ(usageMessage("point:pos=0,0,0:pos=1,1,1"), "--light #1 'point:pos=0,0,0:pos=1,1,1': pos: given twice");
    EXPECT_EQ(usageMessage("directional:dir=0,0,0"),
              "--light #1 'directional:dir=0,0,0': dir: must not be the zero vector");
    EXPECT_EQ(usageMessage("spot:pos=0,0,0:dir=0,0,0"),
              "--light #1 'spot:pos=0,0,0:dir=0,0,0': dir: must not be the zero vector");
    EXPECT_EQ(usageMessage("directional:color=1,-1,1"),
              "--light #1 'directional:color=1,-1,1': color: expected R,G,B (each >= 0)");
    EXPECT_EQ(usageMessage("directional:ambient=x"),
              "--light #1 'directional:ambient=x': ambient: expected R,G,B (each >= 0)");
    EXPECT_EQ(usageMessage("point:pos=0,0,0:atten=0,0,0"),
              "--light #1 'point:pos=0,0,0:atten=0,0,0': atten: expected kc,kl,kq (each >= 0, not all 0)");
    EXPECT_EQ(usageMessage("point:pos=0,0,0:atten=1,-0.1,0"),
              "--light #1 'point:pos=0,0,0:atten=1,-0.1,0': atten: expected kc,kl,kq (each >= 0, not all 0)");
    for (const char* cone : {"30,20", "20,20", "0,30", "20,90", "20", "20,30,40", "a,b"}) {
        std::string text = std::string("spot:pos=0,0,0:dir=0,-1,0:cone=") + cone;
        EXPECT_EQ(usageMessage(text),
                  "--light #1 '" + text + "': cone: expected inner,outer in degrees, 0 < inner < outer < 90");
    }
}

// The CLI as CLI11 parses it, up to the scene's lights.
struct Parsed {
    SceneOptions options;
    std::vector<Light> lights;
};

Parsed parsed(std::vector<std::string> args) {
    CLI::App app;
    Parsed p;
    addSceneOptions(app, p.options);
    std::reverse(args.begin(), args.end()); // CLI11 takes a vector in reverse order
    app.parse(args);
    p.lights = buildLights(p.options);
    return p;
}

TEST(LightOptions, EachLightFlagTakesOneSpecAndAnyReplacesTheSun) {
    Parsed p = parsed({"--light", "point:pos=0,20,0", "builtin:sphere", "--light", "directional:dir=0,1,0"});
    EXPECT_EQ(p.options.mesh, "builtin:sphere");
    ASSERT_EQ(p.lights.size(), 2u);
    EXPECT_EQ(p.lights[0].type, LightType::Point);
    EXPECT_EQ(p.lights[1].direction, glm::vec3(0, 1, 0));
}

TEST(LightOptions, WithoutLightTheSunFlagsMakeTheOneLight) {
    Parsed p = parsed({"--light-dir", "-1,1,0.5", "--light-diffuse", "1,0.8,0.6"});
    ASSERT_EQ(p.lights.size(), 1u);
    EXPECT_EQ(p.lights[0].direction, glm::vec3(-1, 1, 0.5f));
    EXPECT_EQ(p.lights[0].diffuse, glm::vec3(1, 0.8f, 0.6f));
    expectSameLight(parsed({}).lights.at(0), Light{});
}

TEST(LightOptions, WithBothTheSunComesFirst) {
    Parsed p = parsed({"--light", "point:pos=1,2,3", "--light-ambient", "0,0,0"});
    ASSERT_EQ(p.lights.size(), 2u);
    EXPECT_EQ(p.lights[0].type, LightType::Directional);
    EXPECT_EQ(p.lights[0].ambient, glm::vec3(0.0f));
    EXPECT_EQ(p.lights[1].type, LightType::Point);
}

TEST(LightOptions, AtMostEightLights) {
    std::vector<std::string> eight;
    for (int i = 0; i < 8; ++i) eight.insert(eight.end(), {"--light", "point:pos=0," + std::to_string(i) + ",0"});
    EXPECT_EQ(parsed(eight).lights.size(), 8u);
    std::vector<std::string> nine = eight;
    nine.insert(nine.end(), {"--light", "directional"});
    EXPECT_EQ(errorMessage([&] { parsed(nine); }, ExitCode::Usage), "--light: at most 8 lights, got 9");
    std::vector<std::string> withSun = eight;
    withSun.insert(withSun.end(), {"--light-dir", "0,1,0"});
    EXPECT_EQ(errorMessage([&] { parsed(withSun); }, ExitCode::Usage),
              "--light: at most 8 lights, got 9 (the sun of --light-dir etc. is one)");
}

TEST(LightOptions, SpecularPicksTheModel) {
    EXPECT_EQ(buildRenderOptions(parsed({}).options).specular, SpecularModel::Phong);
    EXPECT_EQ(buildRenderOptions(parsed({"--specular", "blinn"}).options).specular, SpecularModel::Blinn);
    EXPECT_EQ(errorMessage(
                  [&] {
                      buildRenderOptions(parsed({"--specular", "cook"}).options);
                  },
                  ExitCode::Usage),
              "--specular: expected phong|blinn, got 'cook'");
}

TEST(LightOptions, HelpDocumentsTheGrammar) {
    CLI::App app;
    SceneOptions options;
    addSceneOptions(app, options);
    std::string help = app.help();
    for (const char* needle :
         {"--light", "--specular", "directional | point | spot", "atten=kc,kl,kq", "cone=inner,outer"})
        EXPECT_NE(help.find(needle), std::string::npos) << needle;
}

} // namespace
} // namespace phong::cli
