// A 5x7 bitmap font for the plot's labels: digits, capital letters (small
// letters are drawn as capitals) and a little punctuation.
#pragma once

#include <array>
#include <cstdint>

namespace scope {

constexpr int kGlyphWidth = 5, kGlyphHeight = 7;

// Rows top to bottom, bit 4 the leftmost pixel; a blank for a character
// the font does not have.
const std::array<uint8_t, kGlyphHeight> &glyph(char c);

} // namespace scope
