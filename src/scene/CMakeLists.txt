phong_folder(scene phong_image)
