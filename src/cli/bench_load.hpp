// `phong bench --load FILE [--runs N] [--threads T] [--json]`: how fast phong reads a mesh
// file. Consumes the file's path; produces the median of N loads (the whole loadAsset: parse,
// vertices, normals, materials) as seconds, MB/s and triangles/s. The side-by-side comparison
// with tinyobjloader is bench/load/obj_load_bench.cpp (tinyobjloader is never linked here).
#pragma once

#include <string>

namespace phong::cli {

struct LoadBench {
    std::string path;
    int runs = 5;
    int threads = 0; // the loader's (0 = all cores)
    bool json = false;
};

int runLoadBench(const LoadBench& bench); // 0; input errors of the file throw as for render
} // namespace phong::cli
