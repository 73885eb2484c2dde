// Hooks for sanitizer builds only (CMake option PHONG_SANITIZER_HOOKS, on in the asan preset;
// never in release), linked into every executable of such a build: phong itself (the
// integration tests run it as a subprocess), every phong_*_test and the fuzzers.

// A no-op dlclose().
//
// Why: Mesa's EGL loads its DRI driver (swrast_dri.so, which pulls in libLLVM) with dlopen()
// and dlclose()s it again in eglTerminate(). LeakSanitizer looks for leaks at exit, after
// that: the driver's globals, which still pointed at its one-time allocations, are unmapped,
// so those blocks look leaked, and their stacks can no longer be symbolized (frames
// "(<unknown module>)"), so they cannot even be suppressed by library name. Keeping every
// library mapped until exit makes the reports disappear entirely, without suppressions; any
// leak in phong's own code is still reported. Unloading a library early saves nothing in a
// process that is about to exit.
//
// The definition in the executable interposes on libc's: the executable comes first in the
// dynamic linker's lookup order, and the link exports the symbol
// (-Wl,--export-dynamic-symbol=dlclose, CMakeLists.txt) so that libraries loaded later with
// dlopen() bind to it too. It is not declared through <dlfcn.h>, whose declaration carries
// glibc's exception specification and attributes.
extern "C" int dlclose(void* handle) {
    (void)handle;
    return 0; // success, as the real dlclose() reports it
}

// AddressSanitizer's defaults for these executables (ASAN_OPTIONS, read after them, can add to
// or override them): intercept_tls_get_addr=0.
//
// Why: the runtime's __tls_get_addr interceptor records each thread's dynamic TLS blocks (here
// Mesa's and libLLVM's thread_locals) so that LeakSanitizer can scan them. Up to LLVM 16 it
// takes a block whose address is 16 past a 4 KiB boundary for glibc 2.19's layout and reads the
// two words before it as the block's start and size; since glibc 2.25 there is no such header,
// and a malloc'd block lands there by chance — deterministically, for a given sequence of
// allocations. LeakSanitizer's tracer then scans from a small bogus address and dies at exit
// ("Tracer caught signal 11 … LeakSanitizer has encountered a fatal error") after the test has
// passed (google/sanitizers#1322). Without the interceptor the dynamic TLS blocks are still
// found: glibc allocates them with malloc and keeps them in each thread's DTV, which static
// TLS reaches. docs/robustness.md has the recipe that reproduces the crash.
extern "C" __attribute__((used)) const char* __asan_default_options() {
    return "intercept_tls_get_addr=0";
}
