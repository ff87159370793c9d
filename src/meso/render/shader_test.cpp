// The shader library and the bindings: every embedded GLSL stage passes glslangValidator after
// include expansion, every library file is reached by some stage, compile errors name the file
// and line, and the driver's view of every technique's blocks, samplers and attributes matches
// bindings.h.
#include <meso/render/bindings.h>
#include <meso/render/gl_program.h>
#include <meso/render/offscreen.h>
#include <meso/render/shader_library.h>
#include <meso/render/technique_registry.h>
#include <meso/render/techniques/techniques.h>

#include <epoxy/gl.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

namespace meso::render {
namespace {

bool isStage(const std::string& name) { return stageForFile(name) != 0; }

// Every technique, the fetch-counting variants of the benchmark included.
std::vector<std::unique_ptr<Technique>> everyTechnique() {
    std::vector<std::unique_ptr<Technique>> all;
    for (const std::string& name : techniqueNames()) {
        all.push_back(createTechnique(name).value());
        if (std::unique_ptr<Technique> counting = makeFetchCountingTechnique(name))
            all.push_back(std::move(counting));
    }
    return all;
}

// The parameter #defines a stage file is compiled with: those of the techniques that load it
// (techniques sharing a file agree on the slots it reads), none for files no technique loads.
std::map<std::string, std::string> stageDefines() {
    std::map<std::string, std::string> defines;
    for (const std::unique_ptr<Technique>& t : everyTechnique())
        for (const std::string& file : t->info().shaderFiles) {
            std::string& d = defines[file];
            if (d.size() < parameterDefines(t->info()).size()) d = parameterDefines(t->info());
        }
    return defines;
}

TEST(ShaderLibrary, EveryStageFilePassesGlslangValidator) {
    const std::filesystem::path dir =
        std::filesystem::path(std::getenv("MESO_BINARY_DIR") ? std::getenv("MESO_BINARY_DIR")
                                                             : ".") /
        "shader_test_glslang";
    std::filesystem::create_directories(dir);
    int checked = 0;
    const std::map<std::string, std::string> defines = stageDefines();
    for (const std::string& name : shaderNames()) {
        if (!isStage(name)) continue;
        const auto d = defines.find(name);
        Result<ExpandedShader> s =
            expandShader(name, glslPreamble() + (d == defines.end() ? "" : d->second));
        ASSERT_TRUE(s.ok()) << s.error().message();
        std::string flat = name;
        std::replace(flat.begin(), flat.end(), '/', '_');
        const std::filesystem::path file = dir / flat;
        std::ofstream(file) << s->text;
        const std::string command = "glslangValidator " + file.string() + " > " +
                                    (dir / (flat + ".log")).string() + " 2>&1";
        EXPECT_EQ(std::system(command.c_str()), 0) << name << ": see " << (dir / (flat + ".log"));
        ++checked;
    }
    EXPECT_GE(checked, 20);
}

TEST(ShaderLibrary, EveryLibraryFileIsIncludedBySomeStage) {
    std::set<std::string> reached;
    for (const std::string& name : shaderNames()) {
        if (!isStage(name)) continue;
        const Result<ExpandedShader> s = expandShader(name, "");
        ASSERT_TRUE(s.ok()) << name;
        reached.insert(s.value().files.begin(), s.value().files.end());
    }
    for (const std::string& name : shaderNames())
        if (name.ends_with(".glsl")) {
            EXPECT_TRUE(reached.count(name)) << name;
        }
}

TEST(ShaderLibrary, IncludesKeepLineNumbers) {
    Result<ExpandedShader> s = expandShader("phong/phong.frag", "");
    ASSERT_TRUE(s.ok());
    EXPECT_EQ(s->files.front(), "phong/phong.frag");
    EXPECT_NE(s->text.find("#line 1 1"), std::string::npos);
    EXPECT_NE(s->text.find("#line 4 0"), std::string::npos); // after line 3's include
}

TEST(ShaderLibrary, UnknownIncludeIsAnError) {
    EXPECT_FALSE(expandShader("no/such.frag", "").ok());
}

TEST(ShaderLibrary, MapsMesaAndNvidiaLogsToFileAndLine) {
    const std::vector<std::string> files = {"phong/phong.frag", "lib/lighting.glsl"};
    EXPECT_EQ(mapShaderLog("1:12(5): error: `x' undeclared", files),
              "shaders/lib/lighting.glsl:12: error: `x' undeclared\n");
    EXPECT_EQ(mapShaderLog("0(7) : error C1008: undefined variable", files),
              "shaders/phong/phong.frag:7: error C1008: undefined variable\n");
}

TEST(ShaderLibrary, DriverCompileErrorNamesFileAndLine) {
    ASSERT_TRUE(headlessContext(GlProfile::kCore45).ok());
    const std::string bad = "#version 450 core\n#include \"lib/common.glsl\"\nvoid main() {\n"
                            "    undefinedThing = 1.0;\n}\n";
    Result<GlProgram> p = buildProgramFromSources({{"test/broken.frag", bad}});
    ASSERT_FALSE(p.ok());
    EXPECT_EQ(p.error().file, "shaders/test/broken.frag");
    EXPECT_EQ(p.error().place, "line 4");
}

TEST(HeadlessContext, IsOpenGl45CoreWithTessellationAndGeometryShaders) {
    Result<HeadlessContext*> c = headlessContext(GlProfile::kCore45);
    ASSERT_TRUE(c.ok()) << c.error().message();
    const GlInfo& info = (*c)->info();
    EXPECT_GE(info.major * 10 + info.minor, 45);
    EXPECT_TRUE(info.tessellation);
    EXPECT_TRUE(info.geometryShaders);
}

TEST(HeadlessContext, CompatibilityProfileHasArbPrograms) {
    Result<HeadlessContext*> c = headlessContext(GlProfile::kCompatibility45);
    ASSERT_TRUE(c.ok()) << c.error().message();
    EXPECT_TRUE((*c)->info().arbPrograms);
}

// Every GLSL program's active blocks, samplers and attributes as the driver reports them.
void checkProgram(GLuint program, const std::string& what) {
    for (const BlockLayout& block : blockLayouts()) {
        const GLuint index =
            glGetProgramResourceIndex(program, GL_UNIFORM_BLOCK, std::string(block.name).c_str());
        if (index == GL_INVALID_INDEX) continue; // not used by this program
        const GLenum props[] = {GL_BUFFER_BINDING, GL_BUFFER_DATA_SIZE};
        GLint values[2] = {};
        glGetProgramResourceiv(program, GL_UNIFORM_BLOCK, index, 2, props, 2, nullptr, values);
        EXPECT_EQ(values[0], block.binding) << what << " " << block.name;
        EXPECT_EQ(size_t(values[1]), block.size) << what << " " << block.name;
        for (const BlockMember& m : block.members) {
            std::string name = std::string(block.name) + "." + std::string(m.name);
            if (m.name == "values") name += "[0]";
            const GLuint u = glGetProgramResourceIndex(program, GL_UNIFORM, name.c_str());
            ASSERT_NE(u, GL_INVALID_INDEX) << what << " " << name;
            const GLenum offsetProp = GL_OFFSET;
            GLint offset = -1;
            glGetProgramResourceiv(program, GL_UNIFORM, u, 1, &offsetProp, 1, nullptr, &offset);
            EXPECT_EQ(size_t(offset), m.offset) << what << " " << name;
        }
    }
    for (const SamplerBinding& s : samplerBindings()) {
        const GLint location = glGetUniformLocation(program, std::string(s.name).c_str());
        if (location < 0) continue;
        GLint unit = -1;
        glGetUniformiv(program, location, &unit);
        EXPECT_EQ(unit, s.unit) << what << " " << s.name;
    }
    for (const AttributeBinding& a : attributeBindings()) {
        const GLint location = glGetAttribLocation(program, std::string(a.name).c_str());
        if (location >= 0) {
            EXPECT_EQ(location, a.location) << what << " " << a.name;
        }
    }
}

TEST(Bindings, EveryTechniqueProgramMatchesTheHeader) {
    ASSERT_TRUE(headlessContext(GlProfile::kCore45).ok());
    int programs = 0;
    for (const std::unique_ptr<Technique>& t : everyTechnique()) {
        const std::string& name = t->info().name;
        // A technique lists its programs' stage files in order; each program starts at its
        // vertex shader and takes the stages up to the next one (tessellation, geometry,
        // fragment).
        std::vector<std::vector<std::string>> groups;
        for (const std::string& file : t->info().shaderFiles) {
            if (!isStage(file)) continue;
            if (file.ends_with(".vert") || groups.empty()) groups.emplace_back();
            groups.back().push_back(file);
        }
        for (const std::vector<std::string>& stages : groups) {
            Result<GlProgram> p = buildProgram(stages, parameterDefines(t->info()));
            ASSERT_TRUE(p.ok()) << name << ": " << p.error().message();
            checkProgram(p->id(), stages.front());
            ++programs;
        }
    }
    Result<GlProgram> present = buildProgram({"present/present.vert", "present/present.frag"});
    ASSERT_TRUE(present.ok()) << present.error().message();
    checkProgram(present->id(), "present");
    EXPECT_GE(programs, 10);
}

TEST(Bindings, FrameBlockIsStd140Sized) {
    EXPECT_EQ(sizeof(FrameBlock), 6 * 64 + 7 * 16);
    EXPECT_EQ(sizeof(MaterialBlock), 64u);
}

} // namespace
} // namespace meso::render
