#include <meso/jobs/option_names.h>

namespace meso {

const NamedValues<GreenConvention>& greenNames() {
    static const NamedValues<GreenConvention> t{{GreenConvention::kOpenGl, "gl"},
                                                {GreenConvention::kDirectX, "dx"}};
    return t;
}

const NamedValues<Encoding>& encodingChoices() {
    static const NamedValues<Encoding> t = namedValues<Encoding>(encodingNames(), parseEncoding);
    return t;
}

const NamedValues<BlockFormat>& blockFormatChoices() {
    static const NamedValues<BlockFormat> t =
        namedValues<BlockFormat>(blockFormatNames(), parseBlockFormat);
    return t;
}

const NamedValues<Dither>& ditherNames() {
    static const NamedValues<Dither> t{
        {Dither::kNone, "none"}, {Dither::kOrdered, "ordered"}, {Dither::kBlueNoise, "blue-noise"}};
    return t;
}

const NamedValues<Bc7Quality>& bc7QualityNames() {
    static const NamedValues<Bc7Quality> t{{Bc7Quality::kDefault, "default"},
                                           {Bc7Quality::kFast, "fast"},
                                           {Bc7Quality::kSlow, "slow"}};
    return t;
}

const NamedValues<MapSpace>& mapSpaceNames() {
    static const NamedValues<MapSpace> t{{MapSpace::kTangent, "tangent"},
                                         {MapSpace::kObject, "object"}};
    return t;
}

const NamedValues<AstcNormalLayout>& astcNormalNames() {
    static const NamedValues<AstcNormalLayout> t{{AstcNormalLayout::kXxxy, "xxxy"},
                                                 {AstcNormalLayout::kRg, "rg"}};
    return t;
}

const NamedValues<ConvertContent>& convertContentNames() {
    static const NamedValues<ConvertContent> t{{ConvertContent::kAuto, "auto"},
                                               {ConvertContent::kNormal, "normal"},
                                               {ConvertContent::kTexture, "texture"}};
    return t;
}

const NamedValues<DerivativeFilter>& derivativeFilterNames() {
    static const NamedValues<DerivativeFilter> t{{DerivativeFilter::kCentral, "central"},
                                                 {DerivativeFilter::kSobel, "sobel"},
                                                 {DerivativeFilter::kScharr, "scharr"}};
    return t;
}

const NamedValues<EdgeWrap>& edgeWrapNames() {
    static const NamedValues<EdgeWrap> t{{EdgeWrap::kRepeat, "repeat"},
                                         {EdgeWrap::kClamp, "clamp"}};
    return t;
}

const NamedValues<Integration>& integrationNames() {
    static const NamedValues<Integration> t{{Integration::kFourier, "fourier"},
                                            {Integration::kPoisson, "poisson"}};
    return t;
}

const NamedValues<MipMethod>& mipMethodNames() {
    static const NamedValues<MipMethod> t{{MipMethod::kBox, "box"},
                                          {MipMethod::kToksvig, "toksvig"},
                                          {MipMethod::kLean, "lean"},
                                          {MipMethod::kVmf, "vmf"}};
    return t;
}

const NamedValues<MipContent>& mipContentNames() {
    static const NamedValues<MipContent> t{{MipContent::kNormal, "normal"},
                                           {MipContent::kColor, "color"},
                                           {MipContent::kData, "data"}};
    return t;
}

const NamedValues<MipFilter>& mipFilterNames() {
    static const NamedValues<MipFilter> t{
        {MipFilter::kBox, "box"}, {MipFilter::kKaiser, "kaiser"}, {MipFilter::kLanczos, "lanczos"}};
    return t;
}

const NamedValues<EdgeMode>& edgeModeNames() {
    static const NamedValues<EdgeMode> t{{EdgeMode::kClamp, "clamp"},
                                         {EdgeMode::kRepeat, "repeat"}};
    return t;
}

const NamedValues<TangentMethod>& tangentMethodNames() {
    static const NamedValues<TangentMethod> t{{TangentMethod::kMikkTSpace, "mikktspace"},
                                              {TangentMethod::kLengyel, "lengyel"}};
    return t;
}

const NamedValues<RayMode>& rayModeNames() {
    static const NamedValues<RayMode> t{{RayMode::kAuto, "auto"},
                                        {RayMode::kAveraged, "averaged"},
                                        {RayMode::kStraight, "straight"}};
    return t;
}

const NamedValues<BitangentMode>& bitangentNames() {
    static const NamedValues<BitangentMode> t{{BitangentMode::kPerPixel, "per-pixel"},
                                              {BitangentMode::kPerVertex, "per-vertex"}};
    return t;
}

const NamedValues<BakeMatch>& bakeMatchNames() {
    static const NamedValues<BakeMatch> t{{BakeMatch::kNone, "none"}, {BakeMatch::kName, "name"}};
    return t;
}

const NamedValues<BakeMap>& bakeMapChoices() {
    static const NamedValues<BakeMap> t = [] {
        NamedValues<BakeMap> maps;
        for (const BakeMapRow& row : bakeMapTable()) maps.push_back({row.map, row.name});
        return maps;
    }();
    return t;
}

const NamedValues<const EnginePreset*>& presetChoices() {
    static const NamedValues<const EnginePreset*> t = [] {
        NamedValues<const EnginePreset*> presets{{nullptr, "none"}};
        for (const EnginePreset& p : enginePresets()) presets.push_back({&p, p.name});
        return presets;
    }();
    return t;
}

const std::string& optionName(GreenConvention v) { return nameOf(greenNames(), v); }
const std::string& optionName(Encoding v) { return nameOf(encodingChoices(), v); }
const std::string& optionName(BlockFormat v) { return nameOf(blockFormatChoices(), v); }
const std::string& optionName(MapSpace v) { return nameOf(mapSpaceNames(), v); }
const std::string& optionName(MipMethod v) { return nameOf(mipMethodNames(), v); }
const std::string& optionName(MipContent v) { return nameOf(mipContentNames(), v); }
const std::string& optionName(MipFilter v) { return nameOf(mipFilterNames(), v); }
const std::string& optionName(EdgeWrap v) { return nameOf(edgeWrapNames(), v); }

} // namespace meso
