#pragma once
// Block compression of a texture's mips into the BCn formats desktop GPUs sample natively, as a
// game engine's texture importer does (Unity's "Compression: Normal Quality"): a colour map as BC1
// (4 bits a texel), or BC3 (8) when it has alpha; a normal map's x and y as BC5 (8 bits a texel;
// the shaders rebuild z, as Unity's UnpackNormal does). RGBA8 is 32 bits a texel. stb_dxt
// compresses each 4x4 block; blocks that reach past an edge repeat the edge's texels. Plain CPU
// work, without a device: the backend compresses at upload where the device samples BCn
// (textures.cpp), and keeps RGBA8 where it cannot.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/assets/image_io.hpp"

namespace engine::assets {

enum class TextureCompression : std::uint8_t { None, Bc1, Bc3, Bc5 };

// Bytes of one compressed 4x4 block (8 for BC1, 16 for BC3 and BC5; 0 for None).
std::size_t block_bytes(TextureCompression compression);
// Bytes of a width x height mip in that format: whole blocks, ceil(w / 4) x ceil(h / 4).
std::size_t compressed_bytes(std::uint32_t width, std::uint32_t height, TextureCompression compression);

// The mip's blocks, row after row of blocks. BC5 takes the red and green channels; BC1 drops
// alpha. Throws engine::Error for None, or a mip whose pixels do not match its size.
std::vector<std::uint8_t> compress_mip(const RgbaImage& mip, TextureCompression compression);

// What the importer picks: BC5 for a normal map, else BC1, or BC3 when any texel's alpha is under 255.
TextureCompression compression_for(const RgbaImage& image, bool normal_map);

} // namespace engine::assets
