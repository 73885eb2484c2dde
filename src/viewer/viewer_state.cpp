// The viewer's starting scene and mesh loading (see viewer_state.hpp).
#include "viewer/viewer_state.hpp"

#include "scene/assets.hpp"

namespace phong::viewer {

ViewerState chapterState(int width, int height) {
    ViewerState state;
    state.options.width = width;
    state.options.height = height;
    state.scene.objects = loadMesh("builtin:teapot");
    return state; // Scene's and Camera's defaults are the chapter's
}

void loadObjects(ViewerState& state, const std::string& spec) {
    std::vector<Object> objects = loadMesh(spec);
    state.scene.objects = std::move(objects);
    state.object = 0;
    if (spec.rfind("builtin:", 0) != 0) {
        float aspect = float(state.options.width) / float(state.options.height);
        CameraRequest given;
        given.fovy = state.scene.camera.fovy;
        state.scene.camera = frameObjects(state.scene.objects, given, aspect); // as `phong render MESH`
    }
    state.status = "loaded " + spec;
}

} // namespace phong::viewer
