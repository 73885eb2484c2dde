# phong — the two commands of the README, and a few more.
#   make demo    install what is missing, build, render the chapter's teapot to phong-demo.png
#   make test    install what is missing, build, run every test
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= 2

.PHONY: all deps build demo test bench golden docs format clean fuzz asan-test viewer-deps web serve install

all: build

deps:
	@scripts/install-deps.sh

$(BUILD)/build.ninja: CMakeLists.txt CMakePresets.json | deps
	cmake --preset $(PRESET)

build: deps $(BUILD)/build.ninja
	cmake --build $(BUILD) -j$(JOBS)

demo: build
	$(BUILD)/phong render builtin:teapot -o phong-demo.png
	@echo "wrote phong-demo.png"

test: viewer-deps build
	ctest --test-dir $(BUILD) -j$(JOBS) --output-on-failure --timeout 600

# The library, headers, CMake package, phong.pc, the program, its man page and the Python
# package (into PREFIX's lib/python3.X/dist-packages): `make install PREFIX=$$HOME/.local`.
PREFIX ?= /usr/local
install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

bench: build
	$(BUILD)/phong bench builtin:teapot --size 1920x1080 --frames 20 --threads 2

# Regenerates the golden images in tests/golden/ from the current build (look at them first).
golden: build
	PHONG_UPDATE_GOLDEN=1 ctest --test-dir $(BUILD) -R Golden --output-on-failure

# The test suite under AddressSanitizer + UndefinedBehaviorSanitizer (the asan preset: clang,
# one build for these tests and for the fuzzers below). Leak detection is on, with no
# suppressions: the build's no-op dlclose() keeps Mesa's driver mapped until LeakSanitizer's
# check at exit, and its default options turn off a misreading of dynamic TLS that crashed
# LeakSanitizer's tracer (cmake/sanitizer_hooks.cpp).
SAN_ENV := ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
	UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
asan-test: deps
	cmake --preset asan
	cmake --build build/asan -j$(JOBS)
	$(SAN_ENV) ctest --test-dir build/asan -j$(JOBS) --output-on-failure --timeout 900

# libFuzzer targets (fuzz/, in the asan preset's build): each runs FUZZ_SECONDS on its seed
# corpus fuzz/corpus/NAME. After `make asan-test` nothing is left to build.
FUZZ_SECONDS ?= 60
fuzz: deps
	cmake --preset asan
	cmake --build build/asan --target phong_fuzzers -j$(JOBS)
	fuzz/run.sh $(FUZZ_SECONDS)

# Regenerates the README's images in docs/images/ (look at them before committing).
docs: build
	scripts/docs-images.sh $(BUILD)/phong

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build

# The viewer's optional tools: xvfb, emscripten, chromium (apt) and playwright-core (npm,
# from package-lock.json; it never downloads a browser). Tests that need one skip without it.
viewer-deps:
	-@scripts/install-deps.sh --web
	-@PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error

# The viewer in the browser: build/web/index.html + index.js + index.wasm (README "Viewer").
web:
	@scripts/install-deps.sh --web
	web/build.sh build/web

serve: web
	@echo "phong: serving build/web at http://127.0.0.1:8000/ (Ctrl-C stops)"
	python3 -m http.server 8000 --bind 127.0.0.1 --directory build/web
