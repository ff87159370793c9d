#include <meso/core/result.h>

namespace meso {

std::string Error::message() const {
    std::string text = problem;
    if (!file.empty()) text += " '" + file + "'";
    if (!place.empty()) text += " (" + place + ")";
    return text;
}

Error inputError(std::string file, std::string problem, std::string place) {
    return Error{std::move(file), std::move(place), std::move(problem), ExitCode::kInput};
}

Error outputError(std::string file, std::string problem) {
    return Error{std::move(file), {}, std::move(problem), ExitCode::kOutput};
}

Error usageError(std::string problem, std::string file) {
    return Error{std::move(file), {}, std::move(problem), ExitCode::kUsage};
}

Error failure(ExitCode code, std::string problem, std::string file) {
    return Error{std::move(file), {}, std::move(problem), code};
}

} // namespace meso
