#include <meso/core/result.h>

namespace meso {

std::string Error::message() const {
    std::string text = problem;
    if (!file.empty()) text += " '" + file + "'";
    if (!place.empty()) text += " (" + place + ")";
    return text;
}

Error inputError(std::string file, std::string problem, std::string place) {
    return Error{std::move(file), std::move(place), std::move(problem), ErrorKind::kInput};
}

Error outputError(std::string file, std::string problem) {
    return Error{std::move(file), {}, std::move(problem), ErrorKind::kOutput};
}

Error usageError(std::string problem) { return usageError({}, std::move(problem)); }

Error usageError(std::string file, std::string problem) {
    return Error{std::move(file), {}, std::move(problem), ErrorKind::kUsage};
}

Error failure(ErrorKind kind, std::string problem) { return failure(kind, {}, std::move(problem)); }

Error failure(ErrorKind kind, std::string file, std::string problem) {
    return Error{std::move(file), {}, std::move(problem), kind};
}

} // namespace meso
