// The jobs' typed options with the names the command line, job files and messages give them
// (core/named_values.h): one table per kind of option, shared by every job that takes it.
#pragma once

#include <meso/bake/bake_maps.h>
#include <meso/bake/bake_outputs.h>
#include <meso/bake/ray_directions.h>
#include <meso/core/named_values.h>
#include <meso/jobs/option_kinds.h>
#include <meso/filter/color_mips.h>
#include <meso/filter/normal_mips.h>
#include <meso/maps/block_compression.h>
#include <meso/maps/dither.h>
#include <meso/maps/encoding.h>
#include <meso/maps/height_to_normal.h>
#include <meso/maps/normal_map_detect.h>
#include <meso/maps/normal_to_height.h>
#include <meso/tangent/frame.h>
#include <meso/tangent/tangent_space.h>

#include <optional>

namespace meso {

const NamedValues<GreenConvention>& greenNames();     // gl, dx
const NamedValues<Encoding>& encodingChoices();       // encoding.h's names
const NamedValues<BlockFormat>& blockFormatChoices(); // the formats meso writes
const NamedValues<Dither>& ditherNames();             // none, ordered, blue-noise
const NamedValues<Bc7Quality>& bc7QualityNames();     // default, fast, slow
const NamedValues<MapSpace>& mapSpaceNames();         // tangent, object
const NamedValues<AstcNormalLayout>& astcNormalNames();
const NamedValues<ConvertContent>& convertContentNames();
const NamedValues<DerivativeFilter>& derivativeFilterNames();
const NamedValues<EdgeWrap>& edgeWrapNames(); // repeat, clamp
const NamedValues<Integration>& integrationNames();
const NamedValues<MipMethod>& mipMethodNames();
const NamedValues<MipContent>& mipContentNames();
const NamedValues<MipFilter>& mipFilterNames();
const NamedValues<EdgeMode>& edgeModeNames(); // clamp, repeat
const NamedValues<TangentMethod>& tangentMethodNames();
const NamedValues<RayMode>& rayModeNames();
const NamedValues<BitangentMode>& bitangentNames();
const NamedValues<BakeMatch>& bakeMatchNames();
const NamedValues<BakeMap>& bakeMapChoices(); // every map --map takes
// The engine presets by name, "none" (null) first.
const NamedValues<const EnginePreset*>& presetChoices();

// The name of a typed option's value as the user gives it (the first table above holding
// its type); "auto" / "same" for an unset optional where `none` says so.
const std::string& optionName(GreenConvention v);
const std::string& optionName(Encoding v);
const std::string& optionName(BlockFormat v);
const std::string& optionName(MapSpace v);
const std::string& optionName(MipMethod v);
const std::string& optionName(MipContent v);
const std::string& optionName(MipFilter v);
const std::string& optionName(EdgeWrap v);

} // namespace meso
