// The names and layouts of the baker's maps (baker.h), apart from the baker itself so that
// code that only reads bake jobs needs none of it.
#include <meso/bake/baker.h>

namespace meso {

const char* toString(BakeMap map) {
    switch (map) {
    case BakeMap::kNormal: return "normal";
    case BakeMap::kObjectNormal: return "object-normal";
    case BakeMap::kHeight: return "height";
    case BakeMap::kDisplacement: return "displacement";
    case BakeMap::kAmbientOcclusion: return "ao";
    case BakeMap::kMissMask: return "misses";
    case BakeMap::kCurvature: return "curvature";
    case BakeMap::kThickness: return "thickness";
    case BakeMap::kBentNormal: return "bent-normal";
    case BakeMap::kPosition: return "position";
    case BakeMap::kMaterialId: return "material-id";
    case BakeMap::kPartId: return "part-id";
    case BakeMap::kVertexColor: return "vertex-color";
    case BakeMap::kBaseColor: return "base-color";
    }
    return "?";
}

int channelCount(BakeMap map) {
    switch (map) {
    case BakeMap::kHeight:
    case BakeMap::kDisplacement:
    case BakeMap::kAmbientOcclusion:
    case BakeMap::kMissMask:
    case BakeMap::kCurvature:
    case BakeMap::kThickness: return 1;
    default: return 3;
    }
}

bool isColorMap(BakeMap map) {
    return map == BakeMap::kVertexColor || map == BakeMap::kBaseColor || isIdMap(map);
}

bool isIdMap(BakeMap map) { return map == BakeMap::kMaterialId || map == BakeMap::kPartId; }

bool readsHighAttributes(BakeMap map) { return map == BakeMap::kCurvature || isColorMap(map); }

} // namespace meso
