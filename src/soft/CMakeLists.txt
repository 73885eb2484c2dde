phong_folder(soft phong_scene Threads::Threads)
