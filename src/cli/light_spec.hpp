// The `--light` grammar: consumes one option's text, e.g. `point:pos=0,20,0:atten=1,0,0.001`;
// produces a phong::Light, or a usageError that names the light (its 1-based index among the
// --light options and its text) and the field. formatLightSpec writes a Light back in the
// same grammar (for --verbose and the round-trip tests).
//
//   TYPE[:key=value]...        TYPE = directional | point | spot
//
//   key        value        meaning                                     types       default
//   dir        X,Y,Z        directional: the direction *to* the light   dir., spot  1,1,1 (dir.);
//                           spot: the direction the light shines                    spot: required
//   pos        X,Y,Z        world-space position                        point, spot required
//   color      R,G,B        sd and ss together                          all         0.9 and 1
//   diffuse    R,G,B        sd (wins over color, in any order)          all         0.9,0.9,0.9
//   specular   R,G,B        ss (wins over color, in any order)          all         1,1,1
//   ambient    R,G,B        sa (every light adds its own)               all         0.2,0.2,0.2
//   atten      kc,kl,kq     1/(kc + kl·d + kq·d²) on sd and ss          point, spot 1,0,0
//   cone       inner,outer  half-angles in degrees, 0 < inner < outer < 90   spot   20,30
//
// Every default but cone's is the chapter's sun's (phong::Light{}), so a spec says only what
// differs; note that ambient adds up: eight default lights give sa = 1.6.
// cone's inner < outer is strict: GLSL's smoothstep(cosOuter, cosInner, x) is undefined
// when its edges meet. Colours are ≥ 0 (above 1 is a bright light); each key at most once.
// The spec's shape (type, keys, required keys) is checked before any value is read.
#pragma once

#include <phong/light.hpp>

#include <string>
#include <string_view>

namespace phong::cli {

// `index` is the light's 1-based position among the --light options, for messages:
// `--light #2 'spot:pos=1,2,3': missing dir`.
Light parseLightSpec(std::string_view text, int index);

// Every key the light's type accepts, in the table's order; numbers in their shortest form
// that reads back to the same float (the cone's degrees to 6 significant digits).
std::string formatLightSpec(const Light& light);

// The grammar as `phong render --help` prints it below the options.
std::string lightSpecHelp();

} // namespace phong::cli
