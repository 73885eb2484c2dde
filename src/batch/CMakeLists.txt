phong_folder(batch phong_gl phong_soft phong_scene phong_image nlohmann_json::nlohmann_json)
