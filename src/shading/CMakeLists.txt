# phong.hpp is header-only; the library holds the std140 mirrors' checks and the tests.
phong_folder(shading)
