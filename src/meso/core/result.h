// Errors that come from input (a corrupt file, an unsupported format, a GLSL compile error)
// travel as values: Result<T> holds either a T or an Error naming the file, the place in it
// where known, and the problem. Programmer errors use MESO_CHECK instead (check.h).
#pragma once

#include <string>
#include <utility>
#include <variant>

namespace meso {

// The class of an error, which is also the exit code of the `meso` command (listed in the README).
enum class ErrorKind : int {
    kOk = 0,
    kFailure = 1,        // the work ran but its result is not acceptable (e.g. every ray missed)
    kUsage = 2,          // bad arguments
    kInput = 3,          // an input file is missing, unreadable or invalid
    kOutput = 4,         // an output cannot be written (or would overwrite an input)
    kMissingFeature = 5, // the machine lacks something needed (e.g. OpenGL 4.5)
};

struct Error {
    std::string file;    // the file the problem is in or about; may be empty
    std::string place;   // where in the file ("line 12", "face 7", "texel (3, 4)"); may be empty
    std::string problem; // what is wrong, lower case, no trailing period
    ErrorKind kind = ErrorKind::kInput;

    // One line, "<problem> '<file>' (<place>)", without the "error: " prefix the CLI adds.
    std::string message() const;
};

// The helpers take their strings in one order, the file first: (file, problem[, place]).
// `file` names the input, the output, or the job or scene file a bad option came from.
Error inputError(std::string file, std::string problem, std::string place = {});
Error outputError(std::string file, std::string problem);
// A bad option or option value (exit code 2), from the command line (no file) or a file.
Error usageError(std::string problem);
Error usageError(std::string file, std::string problem);
// Any other kind of failure, for example ErrorKind::kMissingFeature.
Error failure(ErrorKind kind, std::string problem);
Error failure(ErrorKind kind, std::string file, std::string problem);

template <class T>
class [[nodiscard]] Result {
public:
    Result(T value) : mState(std::in_place_index<0>, std::move(value)) {}
    Result(Error error) : mState(std::in_place_index<1>, std::move(error)) {}

    bool ok() const { return mState.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<0>(mState); }
    const T& value() const& { return std::get<0>(mState); }
    T&& value() && { return std::get<0>(std::move(mState)); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }

    const Error& error() const { return std::get<1>(mState); }

private:
    std::variant<T, Error> mState;
};

// Result<void>: success or an Error.
template <>
class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : mError(std::move(error)), mOk(false) {}

    bool ok() const { return mOk; }
    explicit operator bool() const { return mOk; }
    const Error& error() const { return mError; }

private:
    Error mError;
    bool mOk = true;
};

using Status = Result<void>;

} // namespace meso

// Returns the error of a failed Result from the enclosing function.
#define MESO_TRY(expr)                                                                             \
    do {                                                                                           \
        if (auto mesoTryResult_ = (expr); !mesoTryResult_.ok()) return mesoTryResult_.error();     \
    } while (0)
