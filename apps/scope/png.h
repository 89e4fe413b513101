// A picture to draw on with Cairo, and its PNG (Cairo's writer, libpng
// underneath): 8-bit RGB, no alpha, no time stamp, so the same drawing
// gives the same bytes.
#pragma once

#include <cairo.h>

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

namespace scope {

using Bytes = std::vector<uint8_t>;
using Rgb = std::array<uint8_t, 3>;

class Picture {
public:
    // Throws std::invalid_argument for a size that is not positive, or one
    // Cairo cannot make.
    Picture(int width, int height);
    int width() const;
    int height() const;
    // A context drawing on the picture; Cairo keeps the picture alive as long.
    std::unique_ptr<cairo_t, void (*)(cairo_t *)> draw();
    Rgb at(int x, int y) const;
    // Cairo's API takes no const even where it only reads.
    cairo_surface_t *surface() const { return surface_.get(); }

private:
    std::unique_ptr<cairo_surface_t, void (*)(cairo_surface_t *)> surface_;
};

// Throws std::runtime_error with Cairo's reason if it cannot write one.
Bytes encode_png(const Picture &picture);

} // namespace scope
