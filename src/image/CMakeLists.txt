phong_folder(image PNG::PNG JPEG::JPEG Freetype::Freetype GIF::GIF OpenEXR::OpenEXR $<$<BOOL:${WEBP_FOUND}>:PkgConfig::WEBP>)
# PHONG_HAVE_WEBP only where code includes libwebp: here and in the tests' encoders (tests/).
target_compile_definitions(phong_image PRIVATE PHONG_HAVE_WEBP=$<BOOL:${WEBP_FOUND}>)
