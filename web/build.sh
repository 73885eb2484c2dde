#!/usr/bin/env bash
# The browser build of the viewer: consumes src/ (scene loaders, the gl back end, the
# viewer's shared parts), shaders/ and web/; produces OUT/index.html, index.js, index.wasm
# (WebGL 2, the same GLSL ES 3.00 shaders embedded as the desktop build embeds them).
# Uses Debian's emscripten 3.1.6 with DESIGN.md §6's workarounds. Objects are kept in
# OUT/obj and rebuilt only when their source is newer, so a second run is quick.
#   web/build.sh [OUT]        (default build/web)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=$(mkdir -p "${1:-$root/build/web}" && cd "${1:-$root/build/web}" && pwd)
export NODE_PATH=/usr/share/nodejs # Debian's em++ needs it to find Debian's acorn
command -v em++ >/dev/null || { echo "web/build.sh: em++ not found (scripts/install-deps.sh --web)" >&2; exit 1; }

# em++ must not see the host's /usr/include (its libc headers); only the header-only
# libraries the sources use are linked in.
mkdir -p "$out/obj" "$out/include"
ln -sfn /usr/include/glm "$out/include/glm"
ln -sfn /usr/include/nlohmann "$out/include/nlohmann"

shaders=$(ls "$root"/shaders/*.vert "$root"/shaders/*.frag "$root"/shaders/*.glsl | paste -sd ';')
# Regenerated each run, replaced only when it changed, so that its object is not rebuilt.
cmake -DOUT="$out/embedded_shaders.new.cpp" "-DSHADERS=$shaders" -P "$root/cmake/embed_shaders.cmake"
cmp -s "$out/embedded_shaders.new.cpp" "$out/embedded_shaders.cpp" || mv "$out/embedded_shaders.new.cpp" "$out/embedded_shaders.cpp"
rm -f "$out/embedded_shaders.new.cpp"

sources=("$out/embedded_shaders.cpp" "$root"/web/*.cpp)
for f in "$root"/src/scene/*.cpp; do [[ $f == *_test.cpp ]] || sources+=("$f"); done
for f in program shader_variants shadow_pass mesh_buffers texture_upload gl_error gl_renderer fbo; do
  sources+=("$root/src/gl/$f.cpp")
done
for f in orbit controls viewer_state frame input; do sources+=("$root/src/viewer/$f.cpp"); done

flags=(-std=c++20 -O2 -fexceptions -Wall -Wextra -Werror -Wno-missing-field-initializers
       -isystem "$root/web/compat" -I"$root/include" -I"$root/src" -isystem "$out/include"
       -DPHONG_VERSION=\"web\" -DPHONG_SOURCE_DIR=\"\")
# The objects compile WEB_JOBS at a time (default: one per core); a failed one stops the build.
jobs_max=${WEB_JOBS:-$(nproc)}
objects=()
for src in "${sources[@]}"; do
  obj="$out/obj/$(echo "${src#$root/}" | tr '/' '_').o"
  objects+=("$obj")
  # Rebuild when the source or any header of the project is newer than the object.
  if [[ ! -f $obj || $src -nt $obj || -n $(find "$root/src" "$root/include" -name '*.hpp' -newer "$obj" -print -quit) ]]; then
    echo "em++ ${src#$root/}"
    rm -f "$obj"
    em++ "${flags[@]}" -c "$src" -o "$obj" &
    while (($(jobs -rp | wc -l) >= jobs_max)); do wait -n; done
  fi
done
while (($(jobs -rp | wc -l) > 0)); do wait -n; done

exports='_main,_phong_controls,_phong_set,_phong_add_light,_phong_remove_light,_phong_set_spin,_phong_frame_ms,_phong_load,_phong_capture,_phong_capture_width,_phong_capture_height'
em++ -O2 -fexceptions "${objects[@]}" -o "$out/index.html" \
  -sUSE_GLFW=3 -sMAX_WEBGL_VERSION=2 -sMIN_WEBGL_VERSION=2 -sFULL_ES3 \
  -sALLOW_MEMORY_GROWTH=1 -sFORCE_FILESYSTEM=1 -sMINIFY_HTML=0 \
  -sEXPORTED_FUNCTIONS="$exports" -sEXPORTED_RUNTIME_METHODS=ccall,UTF8ToString,FS,HEAPU8 \
  --shell-file "$root/web/shell.html"
echo "web/build.sh: wrote $out/index.html"
