#include <meso/render/shader_library.h>

#include <fmt/format.h>

#include <algorithm>
#include <regex>
#include <sstream>

namespace meso {
struct EmbeddedShader {
    std::string_view name;
    std::string_view text;
};
std::pair<const EmbeddedShader*, int> embeddedShaders();
} // namespace meso

namespace meso::render {

namespace {

struct Expander {
    std::string preamble;
    std::string rootName, rootText; // a stage given as text (expandShaderText)
    ExpandedShader out;
    std::vector<std::string> stack;

    Status expand(std::string_view name) {
        Result<std::string_view> text = !rootName.empty() && name == rootName
                                            ? Result<std::string_view>(std::string_view(rootText))
                                            : shaderText(name);
        if (!text) return text.error();
        if (std::find(stack.begin(), stack.end(), name) != stack.end())
            return inputError("shaders/" + std::string(name), "include cycle");
        const int fileIndex = int(out.files.size());
        out.files.emplace_back(name);
        stack.emplace_back(name);
        std::istringstream lines{std::string(*text)};
        std::string line;
        int lineNumber = 0;
        if (fileIndex > 0) out.text += fmt::format("#line 1 {}\n", fileIndex);
        while (std::getline(lines, line)) {
            ++lineNumber;
            if (fileIndex == 0 && lineNumber == 1 && line.rfind("#version", 0) == 0) {
                out.text += line + "\n" + preamble + fmt::format("#line 2 {}\n", fileIndex);
                continue;
            }
            const size_t start = line.find_first_not_of(" \t");
            if (start != std::string::npos && line.compare(start, 8, "#include") == 0) {
                const size_t open = line.find('"', start);
                const size_t close = open == std::string::npos ? open : line.find('"', open + 1);
                if (close == std::string::npos)
                    return inputError("shaders/" + std::string(name),
                                      "#include needs a file name in quotes",
                                      fmt::format("line {}", lineNumber));
                const std::string included = line.substr(open + 1, close - open - 1);
                if (std::find(out.files.begin(), out.files.end(), included) == out.files.end() ||
                    std::find(stack.begin(), stack.end(), included) != stack.end()) {
                    MESO_TRY(expand(included));
                    out.text += fmt::format("#line {} {}\n", lineNumber + 1, fileIndex);
                } else {
                    out.text += "\n"; // already included: keep the line count
                }
                continue;
            }
            out.text += line + "\n";
        }
        stack.pop_back();
        return {};
    }
};

} // namespace

std::vector<std::string> shaderNames() {
    const auto [shaders, count] = embeddedShaders();
    std::vector<std::string> names;
    for (int i = 0; i < count; ++i) names.emplace_back(shaders[i].name);
    return names;
}

Result<std::string_view> shaderText(std::string_view name) {
    const auto [shaders, count] = embeddedShaders();
    for (int i = 0; i < count; ++i)
        if (shaders[i].name == name) return shaders[i].text;
    return inputError("shaders/" + std::string(name), "no such shader file");
}

Result<ExpandedShader> expandShader(std::string_view name, const std::string& preamble) {
    Expander expander;
    expander.preamble = preamble;
    MESO_TRY(expander.expand(name));
    return std::move(expander.out);
}

Result<ExpandedShader> expandShaderText(std::string_view name, std::string_view text,
                                        const std::string& preamble) {
    Expander expander;
    expander.preamble = preamble;
    expander.rootName = std::string(name);
    expander.rootText = std::string(text);
    MESO_TRY(expander.expand(name));
    return std::move(expander.out);
}

std::string mapShaderLog(std::string_view log, const std::vector<std::string>& files) {
    // Mesa "0:12(3): error", NVIDIA "0(12) : error", glslang "ERROR: 0:12: '...'".
    static const std::regex location(
        R"(^(ERROR: |WARNING: )?(\d+)(?::(\d+)(?:\(\d+\))?|\((\d+)\))\s*:\s*)");
    std::istringstream lines{std::string(log)};
    std::string line, out;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_search(line, m, location)) {
            const size_t file = size_t(std::stoul(m[2].str()));
            const std::string lineNumber = m[3].matched ? m[3].str() : m[4].str();
            const std::string name =
                file < files.size() ? "shaders/" + files[file] : "source " + m[2].str();
            std::string prefix = m[1].matched ? m[1].str() : "";
            out += name + ":" + lineNumber + ": " + prefix + m.suffix().str() + "\n";
        } else if (!line.empty()) {
            out += line + "\n";
        }
    }
    return out;
}

} // namespace meso::render
