#include "scope/png.h"

#include <stdexcept>
#include <string>

namespace scope {

// RGB24: no alpha channel, so the PNG has none either (colour type 2).
Picture::Picture(int width, int height)
    : surface_(cairo_image_surface_create(CAIRO_FORMAT_RGB24, width, height), cairo_surface_destroy) {
    if (width <= 0 || height <= 0 || cairo_surface_status(surface_.get()) != CAIRO_STATUS_SUCCESS)
        throw std::invalid_argument("picture: cannot make a " + std::to_string(width) + "x" + std::to_string(height) +
                                    " picture");
}

int Picture::width() const { return cairo_image_surface_get_width(surface_.get()); }

int Picture::height() const { return cairo_image_surface_get_height(surface_.get()); }

std::unique_ptr<cairo_t, void (*)(cairo_t *)> Picture::draw() { return {cairo_create(surface_.get()), cairo_destroy}; }

// A pixel is a native-endian 32-bit word 0x00RRGGBB.
Rgb Picture::at(int x, int y) const {
    if (x < 0 || x >= width() || y < 0 || y >= height())
        throw std::out_of_range("picture: pixel " + std::to_string(x) + "," + std::to_string(y) + " is outside");
    cairo_surface_t *s = surface_.get();
    cairo_surface_flush(s);
    const unsigned char *row =
        cairo_image_surface_get_data(s) + static_cast<std::ptrdiff_t>(y) * cairo_image_surface_get_stride(s);
    uint32_t p = reinterpret_cast<const uint32_t *>(row)[x];
    return {static_cast<uint8_t>(p >> 16), static_cast<uint8_t>(p >> 8), static_cast<uint8_t>(p)};
}

namespace {

cairo_status_t append(void *closure, const unsigned char *data, unsigned int length) {
    static_cast<Bytes *>(closure)->insert(static_cast<Bytes *>(closure)->end(), data, data + length);
    return CAIRO_STATUS_SUCCESS;
}

} // namespace

Bytes encode_png(const Picture &picture) {
    Bytes out;
    cairo_status_t status = cairo_surface_write_to_png_stream(picture.surface(), append, &out);
    if (status != CAIRO_STATUS_SUCCESS)
        throw std::runtime_error(std::string("png: ") + cairo_status_to_string(status));
    return out;
}

} // namespace scope
