// Triangle setup, AVX-512VL build: setup_avx2.cpp's 8-lane setup compiled again with the
// AVX-512 flags (and no FMA contraction), as setupTrianglesAvx512vl. The same intrinsics, so
// the same results bit for bit; but with 32 vector registers where AVX2 has 16, the compiler
// keeps the three vertices' edge values in registers instead of spilling them to the stack
// through the whole function. Primitive assembly calls it where avx512Available().
//
// Consumes and produces: as setupTrianglesAvx2 (setup.hpp).
#if !defined(__AVX512VL__)
#error "setup_avx512vl.cpp must be compiled with the AVX-512 flags"
#endif

#define PHONG_SETUP_TRIANGLES setupTrianglesAvx512vl
#include "setup_avx2.cpp" // NOLINT(bugprone-suspicious-include): one source, two instruction sets
