# The library's own entry points over the folders (include/phong/load.hpp, backend.hpp, aov.hpp):
# what a C++ or Python caller needs beyond the Renderer seam, without the CLI's option text.
phong_folder(library phong_gl phong_soft phong_scene phong_image nlohmann_json::nlohmann_json)
