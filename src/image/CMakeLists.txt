phong_folder(image PNG::PNG JPEG::JPEG Freetype::Freetype GIF::GIF OpenEXR::OpenEXR)
