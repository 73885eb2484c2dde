// EGL display selection and context creation. Consumes the EGL implementation (Mesa's
// surfaceless platform, an EGL device, or the default display); produces EglPlatform's
// context and, for probe() and error messages, the list of what was tried and its answer.
#include "gl/egl_platform.hpp"

#include "gl/gl_error.hpp"

#include <phong/error.hpp>

#include <EGL/eglext.h>

#include <cstring>
#include <mutex>
#include <optional>

namespace phong::gl {

struct EglConnection {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLConfig config = nullptr;
    std::vector<std::string> attempts;

    EglConnection() = default;
    EglConnection(const EglConnection&) = delete;
    EglConnection& operator=(const EglConnection&) = delete;
    ~EglConnection() {
        if (display != EGL_NO_DISPLAY) eglTerminate(display);
        eglReleaseThread();
    }
};

namespace {

const EGLint kContextAttribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 0, EGL_NONE};

bool hasExtension(const char* list, const char* name) {
    if (!list) return false;
    std::size_t len = std::strlen(name);
    for (const char* p = std::strstr(list, name); p; p = std::strstr(p + len, name)) {
        bool startOk = p == list || p[-1] == ' ';
        bool endOk = p[len] == '\0' || p[len] == ' ';
        if (startOk && endOk) return true;
    }
    return false;
}

std::string failed(const char* call) { return std::string(call) + ": " + eglErrorName(eglGetError()); }

// Initializes `display` and checks that it gives a surfaceless OpenGL ES 3.0 context. On
// success returns the config; on failure terminates the display and says why in `why`.
std::optional<EGLConfig> openDisplay(EGLDisplay display, std::string& why) {
    EGLint major = 0, minor = 0;
    if (!eglInitialize(display, &major, &minor)) {
        why = failed("eglInitialize");
        return std::nullopt;
    }
    auto reject = [&](std::string reason) {
        why = std::move(reason);
        eglTerminate(display);
        return std::nullopt;
    };
    if (!hasExtension(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_surfaceless_context"))
        return reject("no EGL_KHR_surfaceless_context");
    if (!eglBindAPI(EGL_OPENGL_ES_API)) return reject(failed("eglBindAPI(EGL_OPENGL_ES_API)"));
    // EGL_SURFACE_TYPE 0: the context draws into framebuffer objects only, so any config will
    // do (the default, EGL_WINDOW_BIT, would rule out surfaceless displays).
    const EGLint configAttribs[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_ES3_BIT, EGL_SURFACE_TYPE, 0, EGL_NONE};
    EGLConfig config = nullptr;
    EGLint count = 0;
    if (!eglChooseConfig(display, configAttribs, &config, 1, &count)) return reject(failed("eglChooseConfig"));
    if (count < 1) return reject("no config with EGL_OPENGL_ES3_BIT");
    EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, kContextAttribs);
    if (context == EGL_NO_CONTEXT) return reject(failed("eglCreateContext(ES 3.0)"));
    eglDestroyContext(display, context);
    return config;
}

// Tries one display; records "NAME: ok" or "NAME: why" and keeps the first that works.
bool tryDisplay(EglConnection& c, const std::string& name, EGLDisplay display, const char* getter) {
    if (display == EGL_NO_DISPLAY) {
        c.attempts.push_back(name + ": " + failed(getter));
        return false;
    }
    std::string why;
    std::optional<EGLConfig> config = openDisplay(display, why);
    c.attempts.push_back(name + ": " + (config ? std::string("ok") : why));
    if (!config) return false;
    c.display = display;
    c.config = *config;
    return true;
}

bool trySurfaceless(EglConnection& c, PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay, const char* clientExts) {
    if (!getPlatformDisplay || !hasExtension(clientExts, "EGL_MESA_platform_surfaceless")) {
        c.attempts.push_back("surfaceless: no EGL_MESA_platform_surfaceless");
        return false;
    }
    EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    return tryDisplay(c, "surfaceless", d, "eglGetPlatformDisplayEXT");
}

bool tryDevices(EglConnection& c, PFNEGLGETPLATFORMDISPLAYEXTPROC getPlatformDisplay, const char* clientExts) {
    auto queryDevices = reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    if (!getPlatformDisplay || !queryDevices || !hasExtension(clientExts, "EGL_EXT_device_enumeration") ||
        !hasExtension(clientExts, "EGL_EXT_platform_device")) {
        c.attempts.push_back("devices: no EGL_EXT_device_enumeration");
        return false;
    }
    EGLDeviceEXT devices[16]; // a bound, not a limit of EGL: more GPUs than this are not tried
    EGLint count = 0;
    if (!queryDevices(16, devices, &count)) {
        c.attempts.push_back("devices: " + failed("eglQueryDevicesEXT"));
        return false;
    }
    if (count == 0) c.attempts.push_back("devices: none");
    for (EGLint i = 0; i < count; ++i) {
        EGLDisplay d = getPlatformDisplay(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (tryDisplay(c, "device " + std::to_string(i), d, "eglGetPlatformDisplayEXT")) return true;
    }
    return false;
}

std::shared_ptr<EglConnection> openConnection() {
    auto c = std::make_shared<EglConnection>();
    // Client extensions are listed on EGL_NO_DISPLAY (EGL_EXT_client_extensions); null if none.
    const char* clientExts = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto getPlatformDisplay =
        hasExtension(clientExts, "EGL_EXT_platform_base")
            ? reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"))
            : nullptr;
    if (trySurfaceless(*c, getPlatformDisplay, clientExts) || tryDevices(*c, getPlatformDisplay, clientExts) ||
        tryDisplay(*c, "default", eglGetDisplay(EGL_DEFAULT_DISPLAY), "eglGetDisplay"))
        return c;
    throw EglUnavailable(std::move(c->attempts));
}

std::string joinAttempts(const std::vector<std::string>& tried) {
    std::string message = "EGL: no OpenGL ES 3.0 context: ";
    for (std::size_t i = 0; i < tried.size(); ++i) message += (i ? "; " : "") + tried[i];
    return message;
}

std::mutex connectionMutex;
std::weak_ptr<EglConnection> sharedConnection;

std::shared_ptr<EglConnection> connection() {
    std::lock_guard<std::mutex> lock(connectionMutex);
    if (auto alive = sharedConnection.lock()) return alive;
    auto fresh = openConnection();
    sharedConnection = fresh;
    return fresh;
}

} // namespace

EglUnavailable::EglUnavailable(std::vector<std::string> tried)
    : Error(ExitCode::Backend, joinAttempts(tried)), attempts_(std::move(tried)) {}

EglPlatform::EglPlatform() : connection_(connection()) {
    eglBindAPI(EGL_OPENGL_ES_API);
    context_ = eglCreateContext(connection_->display, connection_->config, EGL_NO_CONTEXT, kContextAttribs);
    if (context_ == EGL_NO_CONTEXT) throw backendError("EGL: " + failed("eglCreateContext(ES 3.0)"));
}

EglPlatform::~EglPlatform() {
    if (eglGetCurrentContext() == context_) release();
    eglDestroyContext(connection_->display, context_);
}

void EglPlatform::makeCurrent() {
    // eglBindAPI is per thread: a renderer used from a second thread needs it there too.
    eglBindAPI(EGL_OPENGL_ES_API);
    if (!eglMakeCurrent(connection_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, context_))
        throw backendError("EGL: " + failed("eglMakeCurrent(EGL_NO_SURFACE)"));
}

void EglPlatform::release() { eglMakeCurrent(connection_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT); }

const std::vector<std::string>& EglPlatform::attempts() const { return connection_->attempts; }

} // namespace phong::gl
