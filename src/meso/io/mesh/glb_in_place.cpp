#include <meso/io/mesh/glb_in_place.h>

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

namespace meso {

namespace {

uint32_t u32le(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}

} // namespace

std::optional<InPlaceGlb> inPlaceGlb(std::span<const unsigned char> file) {
    if (file.size() < 28 || u32le(file.data() + 4) != 2 || u32le(file.data() + 8) != file.size())
        return std::nullopt;
    const size_t jsonLength = u32le(file.data() + 12);
    if (u32le(file.data() + 16) != 0x4E4F534Au || jsonLength > file.size() - 28) // "JSON"
        return std::nullopt;
    const size_t binAt = 20 + jsonLength;
    const size_t binLength = u32le(file.data() + binAt);
    if (u32le(file.data() + binAt + 4) != 0x004E4942u || binLength > file.size() - binAt - 8)
        return std::nullopt; // "BIN\0"
    nlohmann::json json =
        nlohmann::json::parse(file.data() + 20, file.data() + 20 + jsonLength, nullptr, false);
    if (json.is_discarded() || !json.is_object() || !json.contains("buffers") ||
        !json["buffers"].is_array() || json["buffers"].empty() || !json["buffers"][0].is_object() ||
        json["buffers"][0].contains("uri") || !json["buffers"][0].contains("byteLength") ||
        !json["buffers"][0]["byteLength"].is_number_unsigned() ||
        json["buffers"][0]["byteLength"].get<uint64_t>() > binLength)
        return std::nullopt;
    // tinygltf hands an embedded image its bytes from the buffer: those files keep the copy.
    if (json.contains("images") && json["images"].is_array())
        for (const nlohmann::json& image : json["images"])
            if (!image.is_object() || image.contains("bufferView")) return std::nullopt;
    InPlaceGlb glb;
    glb.bin = file.subspan(binAt + 8, json["buffers"][0]["byteLength"].get<size_t>());
    json["buffers"][0]["byteLength"] = 4;
    std::string text = json.dump();
    text.resize((text.size() + 3) & ~size_t(3), ' ');
    const auto put = [&](uint32_t v) {
        for (int s = 0; s < 32; s += 8) glb.container.push_back(uint8_t(v >> s));
    };
    put(0x46546C67u), put(2), put(uint32_t(12 + 8 + text.size() + 8 + 4));
    put(uint32_t(text.size())), put(0x4E4F534Au);
    glb.container.insert(glb.container.end(), text.begin(), text.end());
    put(4), put(0x004E4942u), put(0);
    return glb;
}

} // namespace meso
