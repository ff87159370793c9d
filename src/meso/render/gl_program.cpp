#include <meso/render/gl_program.h>

#include <meso/render/bindings.h>
#include <meso/render/shader_library.h>

#include <epoxy/gl.h>

#include <algorithm>
#include <cstring>
#include <regex>
#include <sstream>

namespace meso::render {

namespace {

std::string infoLog(GLuint object, bool program) {
    GLint length = 0;
    if (program)
        glGetProgramiv(object, GL_INFO_LOG_LENGTH, &length);
    else
        glGetShaderiv(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(size_t(std::max(length, 1)), '\0');
    if (program)
        glGetProgramInfoLog(object, length, nullptr, log.data());
    else
        glGetShaderInfoLog(object, length, nullptr, log.data());
    log.resize(std::strlen(log.c_str()));
    return log;
}

// The first line of a mapped log that names an error, split into file, line and message.
Error compileError(const std::string& mappedLog, const std::string& stageFile) {
    static const std::regex located(R"(^(shaders/[^:]+):(\d+): (.*)$)");
    std::istringstream lines(mappedLog);
    std::string line, first;
    while (std::getline(lines, line)) {
        std::smatch m;
        if (std::regex_match(line, m, located) && line.find("error") != std::string::npos)
            return inputError(m[1].str(), "GLSL compile error: " + m[3].str(),
                              "line " + m[2].str());
        if (first.empty() && !line.empty()) first = line;
    }
    return inputError("shaders/" + stageFile, "GLSL compile error: " + first);
}

} // namespace

GlProgram::~GlProgram() {
    if (mId) glDeleteProgram(mId);
}

GlProgram& GlProgram::operator=(GlProgram&& other) noexcept {
    if (this != &other) {
        if (mId) glDeleteProgram(mId);
        mId = other.mId;
        other.mId = 0;
    }
    return *this;
}

void GlProgram::use() const { glUseProgram(mId); }

unsigned stageForFile(const std::string& name) {
    auto endsWith = [&name](const char* suffix) {
        const size_t n = std::strlen(suffix);
        return name.size() >= n && name.compare(name.size() - n, n, suffix) == 0;
    };
    if (endsWith(".vert")) return GL_VERTEX_SHADER;
    if (endsWith(".tesc")) return GL_TESS_CONTROL_SHADER;
    if (endsWith(".tese")) return GL_TESS_EVALUATION_SHADER;
    if (endsWith(".geom")) return GL_GEOMETRY_SHADER;
    if (endsWith(".frag")) return GL_FRAGMENT_SHADER;
    if (endsWith(".comp")) return GL_COMPUTE_SHADER;
    return 0;
}

Result<GlProgram> buildProgram(const std::vector<std::string>& stageFiles,
                               const std::string& defines) {
    std::vector<std::pair<std::string, std::string>> stages;
    for (const std::string& file : stageFiles) {
        Result<std::string_view> text = shaderText(file);
        if (!text) return text.error();
        stages.emplace_back(file, std::string(*text));
    }
    return buildProgramFromSources(stages, defines);
}

Result<GlProgram>
buildProgramFromSources(const std::vector<std::pair<std::string, std::string>>& stages,
                        const std::string& defines) {
    GlProgram program(glCreateProgram());
    const std::string preamble = glslPreamble() + defines;
    for (const auto& [file, text] : stages) {
        const GLenum stage = stageForFile(file);
        if (stage == 0) return inputError("shaders/" + file, "not a GLSL stage file");
        Result<ExpandedShader> source = expandShaderText(file, text, preamble);
        if (!source) return source.error();
        const GLuint shader = glCreateShader(stage);
        const char* expanded = source->text.c_str();
        glShaderSource(shader, 1, &expanded, nullptr);
        glCompileShader(shader);
        GLint ok = 0;
        glGetShaderiv(shader, GL_COMPILE_STATUS, &ok);
        if (!ok) {
            const std::string log = mapShaderLog(infoLog(shader, false), source->files);
            glDeleteShader(shader);
            return compileError(log, file);
        }
        glAttachShader(program.id(), shader);
        glDeleteShader(shader); // freed with the program
    }
    glLinkProgram(program.id());
    GLint linked = 0;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &linked);
    if (!linked) {
        std::string log = infoLog(program.id(), true);
        std::replace(log.begin(), log.end(), '\n', ' ');
        return inputError("shaders/" + stages.front().first, "GLSL link error: " + log);
    }
    return program;
}

} // namespace meso::render
