// meso's public API: the baker over meshes in memory, its map table, packed files and engine
// presets (the whole bake as one call from files is <meso/jobs.h>'s runBakeJob). Part of
// <meso/meso.h>; the headers it includes are the contract of this module, the module's other
// headers are private to meso.
#pragma once

#include <meso/bake/baker.h>
#include <meso/bake/bake_groups.h>
#include <meso/bake/bake_maps.h>
#include <meso/bake/bake_outputs.h>
