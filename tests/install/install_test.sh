#!/usr/bin/env bash
# `cmake --install` of the built tree into a temporary prefix, then what a user does with it:
# examples/cpp built with find_package(phong 0.2) and with pkg-config, run, and its image
# compared byte for byte with the installed `phong render` of the same scene; `import phong`
# from the prefix's Python path. Reuses the build (nothing of phong is compiled again).
#   install_test.sh BUILD_DIR EXAMPLE_DIR CXX PYTHON|none
set -euo pipefail
build=$1 example=$2 cxx=$3 python=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }

# The layout: public headers only, the versioned library, the package files, program, man page.
installed=$(cd "$prefix/include/phong" && ls)
public=$(cd "$(dirname "$example")/../include/phong" && ls; echo version.hpp)
[[ "$installed" == "$(echo "$public" | sort)" ]] || fail "installed headers differ from include/phong: $installed"
libdir=$(dirname "$(find "$prefix" -name 'libphong.so' | head -1)")
[[ -n "$libdir" && -L "$libdir/libphong.so" ]] || fail "no libphong.so link in $prefix"
soname=$(readelf -d "$libdir/libphong.so" | sed -n 's/.*Library soname: \[\(.*\)\]/\1/p')
[[ "$soname" == "libphong.so.0.2" && -f "$libdir/libphong.so.0.2.0" ]] || fail "SONAME '$soname'"
for f in cmake/phong/phongConfig.cmake cmake/phong/phongConfigVersion.cmake pkgconfig/phong.pc; do
  [[ -f "$libdir/$f" ]] || fail "missing $libdir/$f"
done
[[ -x "$prefix/bin/phong" ]] || fail "missing bin/phong"
[[ -s "$prefix/share/man/man1/phong.1" ]] && grep -q "phong" "$prefix/share/man/man1/phong.1" || fail "missing man page"
[[ "$("$prefix/bin/phong" --version)" == "phong 0.2.0" ]] || fail "installed phong --version"

# examples/cpp, with find_package and with pkg-config.
cmake -S "$example" -B "$work/example" -G Ninja -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release >"$work/configure.log" || { cat "$work/configure.log"; fail "configure examples/cpp"; }
cmake --build "$work/example" >"$work/build.log" || { cat "$work/build.log"; fail "build examples/cpp"; }
export PKG_CONFIG_PATH=$libdir/pkgconfig
# shellcheck disable=SC2046 # pkg-config's flags are several words
"$cxx" -O1 "$example/render_scene.cpp" $(pkg-config --cflags --libs phong) -Wl,-rpath,"$libdir" -o "$work/render_pc" ||
  fail "build examples/cpp with pkg-config"
[[ "$(pkg-config --modversion phong)" == "0.2.0" ]] || fail "pkg-config --modversion"
# ldd's whole output first: `ldd | grep -q` under pipefail fails whenever grep quits at its match
# before ldd has written the rest (SIGPIPE), which made this test fail now and then.
linked=$(ldd "$work/example/render_scene")
[[ "$linked" == *"$libdir/libphong.so.0.2"* ]] || fail "the example does not use the installed library"

lights=(--light directional:dir=1,1,1 --light point:pos=0,40,20:color=1,0.6,0.3:atten=1,0,0.0005)
backends=(soft)
"$prefix/bin/phong" render --backend gl --size 8x8 -o "$work/probe.png" 2>/dev/null && backends+=(gl)
for backend in "${backends[@]}"; do
  for mesh in builtin:teapot "$example/../chapter.json"; do
    what=("$mesh")
    [[ "$mesh" == *.json ]] && what=(--scene "$mesh")
    "$prefix/bin/phong" render "${what[@]}" --backend "$backend" --size 320x240 "${lights[@]}" -o "$work/cli.png"
    "$work/example/render_scene" "$mesh" "$backend" "$work/find_package.png" 320x240 >/dev/null
    "$work/render_pc" "$mesh" "$backend" "$work/pkg_config.png" 320x240 >/dev/null
    cmp "$work/cli.png" "$work/find_package.png" || fail "$backend $mesh: the find_package example differs from phong render"
    cmp "$work/cli.png" "$work/pkg_config.png" || fail "$backend $mesh: the pkg-config example differs from phong render"
    echo "ok: $backend $mesh: both examples draw phong render's bytes"
  done
done

# The Python package from the prefix, over the installed library.
if [[ "$python" != none ]]; then
  site=$(dirname "$(dirname "$(find "$prefix" -path '*/phong/__init__.py' | head -1)")")
  [[ -f "$site/phong/__init__.pyi" ]] || fail "no phong package with stubs under $prefix"
  PYTHONPATH=$site "$python" - "$prefix" "$work" <<'PY' || fail "import phong from the prefix"
import sys
prefix, work = sys.argv[1], sys.argv[2]
import phong
assert phong.__file__.startswith(prefix), phong.__file__
rgba = phong.Renderer("soft").render(phong.builtin("teapot"), 320, 240)
phong.write_png(rgba, work + "/python.png")
maps = open("/proc/self/maps").read()
assert prefix + "/lib" in maps and "libphong.so.0.2" in maps, "the module does not use the installed library"
PY
  "$prefix/bin/phong" render --backend soft --size 320x240 -o "$work/cli.png"
  cmp "$work/cli.png" "$work/python.png" || fail "the installed module's teapot differs from phong render"
  echo "ok: import phong from $site"
fi
echo "ok: the package installed into a temporary prefix works"
