phong_folder(image PNG::PNG JPEG::JPEG)
