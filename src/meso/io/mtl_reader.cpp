#include <meso/io/mtl_reader.h>

#include <meso/io/text_scan.h>

#include <filesystem>

namespace meso {

std::vector<MeshMaterial> parseMtl(std::span<const char> text, const std::string& folder) {
    std::vector<MeshMaterial> materials;
    TextScanner scan(text);
    while (scan.nextLine()) {
        std::string_view keyword = scan.word();
        if (keyword == "newmtl") {
            materials.push_back(MeshMaterial{std::string(scan.rest()), glm::vec4(1.0f), {}, {}});
            continue;
        }
        if (materials.empty()) continue;
        MeshMaterial& m = materials.back();
        if (keyword == "Kd") {
            double rgb[3];
            if (scan.number(rgb[0]) && scan.number(rgb[1]) && scan.number(rgb[2]))
                m.baseColorFactor =
                    glm::vec4(float(rgb[0]), float(rgb[1]), float(rgb[2]), m.baseColorFactor.w);
        } else if (keyword == "d" || keyword == "Tr") {
            double value = 1;
            if (scan.number(value))
                m.baseColorFactor.w = float(keyword == "d" ? value : 1.0 - value);
        } else if (keyword == "map_Kd") {
            // Options (-s 1 1 1, -bm 0.5, ...) come first; the file name is the last word.
            std::string_view name;
            for (std::string_view w = scan.word(); !w.empty(); w = scan.word()) name = w;
            if (!name.empty())
                m.baseColorTexture =
                    (std::filesystem::path(folder) / std::string(name)).lexically_normal().string();
        }
    }
    return materials;
}

} // namespace meso
