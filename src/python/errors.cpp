// phong::Error → the Python exceptions of python/phong/errors.py, with phong's one-line message:
// exit code 2 → phong.UsageError (also a ValueError), 3 → phong.InputError (file and line parsed
// from `FILE:LINE: what` where the message has them), 4 → phong.BackendError.
#include "bindings.hpp"

#include <phong/error.hpp>

#include <regex>

namespace phong::python {

namespace {

// `FILE:LINE: what` → (FILE, LINE); `FILE: what` → (FILE, None).
void setLocation(py::object& error, const std::string& message) {
    static const std::regex withLine(R"(^(.+?):([0-9]+): )");
    static const std::regex fileOnly(R"(^([^ ]+?): )");
    std::smatch match;
    error.attr("file") = py::none();
    error.attr("line") = py::none();
    if (std::regex_search(message, match, withLine)) {
        error.attr("file") = match[1].str();
        error.attr("line") = std::stoi(match[2].str());
    } else if (std::regex_search(message, match, fileOnly)) {
        error.attr("file") = match[1].str();
    }
}

void raise(const Error& e) {
    py::module_ errors = py::module_::import("phong.errors");
    const char* name = e.code() == ExitCode::Usage      ? "UsageError"
                       : e.code() == ExitCode::BadInput ? "InputError"
                       : e.code() == ExitCode::Backend  ? "BackendError"
                                                        : "Error";
    py::object type = errors.attr(name);
    py::object error = type(e.what());
    if (e.code() == ExitCode::BadInput) setLocation(error, e.what());
    PyErr_SetObject(type.ptr(), error.ptr());
}

} // namespace

void bindErrors(py::module_&) {
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const Error& e) {
            raise(e);
        }
    });
}

} // namespace phong::python
