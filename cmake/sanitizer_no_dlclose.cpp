// A no-op dlclose() for sanitizer builds only (CMake option PHONG_NO_DLCLOSE, on in the asan
// preset; never in release). Linked into every executable of such a build: phong itself (the
// integration tests run it as a subprocess), every phong_*_test and the fuzzers.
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
