// A minimal PNG writer (ISO/IEC 15948, RFC 1950/1951): an 8-bit indexed
// image with its palette, the pixel rows in one zlib stream compressed
// with fixed-Huffman deflate blocks and greedy LZ77 matches.  Waveforms are
// long runs of one colour, so matches at distance 1 and one row up do most
// of the work.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace scope {

using Bytes = std::vector<uint8_t>;

uint32_t crc32(const uint8_t *data, std::size_t n, uint32_t crc = 0);
uint32_t adler32(const uint8_t *data, std::size_t n);

// A zlib stream (CMF/FLG, deflate, Adler-32) that inflates to `raw`.
Bytes zlib_compress(const Bytes &raw);

struct IndexedImage {
    int width = 0, height = 0;
    std::vector<std::array<uint8_t, 3>> palette; // RGB, at most 256
    std::vector<uint8_t> pixels;                 // row by row, palette indices
};

// Throws std::invalid_argument for an empty image, a pixel count that does
// not match, an empty or oversized palette, or an index outside it.
Bytes encode_png(const IndexedImage &image);

} // namespace scope
