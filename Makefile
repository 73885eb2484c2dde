# phong — the two commands of the README, and a few more.
#   make demo    install what is missing, build, render the chapter's teapot to phong-demo.png
#   make test    install what is missing, build, run every test
PRESET ?= release
BUILD  := build/$(PRESET)
JOBS   ?= 2

.PHONY: all deps build demo test bench golden format clean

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

test: build
	ctest --test-dir $(BUILD) -j$(JOBS) --output-on-failure --timeout 600

bench: build
	$(BUILD)/phong bench builtin:teapot --size 1920x1080 --frames 20 --threads 2

# Regenerates the golden images in tests/golden/ from the current build (look at them first).
golden: build
	PHONG_UPDATE_GOLDEN=1 ctest --test-dir $(BUILD) -R Golden --output-on-failure

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf build
