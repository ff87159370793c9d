// meso's public API: reading and writing meshes (OBJ, PLY, STL, glTF, Assimp's formats), images,
// normal-map files with their metadata, DDS / KTX2 textures and mip chains, glTF with tangents.
// Part of <meso/meso.h>; the headers it includes are the contract of this module, the module's
// other headers are private to meso.
#pragma once

#include <meso/io/mesh/mesh_io.h>
#include <meso/io/image/image_io.h>
#include <meso/io/image/normal_map_file.h>
#include <meso/io/texture/block_texture.h>
#include <meso/io/texture/mip_chain_io.h>
#include <meso/io/mesh/gltf_writer.h>
