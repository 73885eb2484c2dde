phong_folder(scene phong_image nlohmann_json::nlohmann_json)
