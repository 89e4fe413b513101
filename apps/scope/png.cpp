#include "scope/png.h"

#include <stdexcept>
#include <string>

namespace scope {

namespace {

// CRC-32 of ISO 3309 / ITU-T V.42, reflected polynomial 0xEDB88320.
std::array<uint32_t, 256> crc_table() {
    std::array<uint32_t, 256> t{};
    for (uint32_t n = 0; n < 256; ++n) {
        uint32_t c = n;
        for (int k = 0; k < 8; ++k)
            c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
        t[n] = c;
    }
    return t;
}

// Deflate's bit order: values least significant bit first, Huffman codes
// most significant bit first.
class BitWriter {
public:
    void bits(uint32_t value, int count) {
        for (int i = 0; i < count; ++i)
            bit((value >> i) & 1);
    }
    void code(uint32_t code, int length) {
        for (int i = length - 1; i >= 0; --i)
            bit((code >> i) & 1);
    }
    Bytes finish() {
        if (fill_)
            out_.push_back(acc_);
        return std::move(out_);
    }

private:
    void bit(uint32_t b) {
        acc_ = static_cast<uint8_t>(acc_ | (b << fill_));
        if (++fill_ == 8) {
            out_.push_back(acc_);
            acc_ = 0;
            fill_ = 0;
        }
    }
    Bytes out_;
    uint8_t acc_ = 0;
    int fill_ = 0;
};

// RFC 1951 3.2.6: the fixed literal/length code.
void literal(BitWriter &w, unsigned v) {
    if (v < 144)
        w.code(0x30 + v, 8);
    else if (v < 256)
        w.code(0x190 + v - 144, 9);
    else if (v < 280)
        w.code(v - 256, 7);
    else
        w.code(0xC0 + v - 280, 8);
}

// RFC 1951 3.2.5: base values and extra bits of the length and distance codes.
constexpr std::array<unsigned, 29> kLenBase{3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                            31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr std::array<int, 29> kLenExtra{0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                        2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
constexpr std::array<unsigned, 30> kDistBase{1,   2,   3,   4,   5,   7,    9,    13,   17,   25,
                                             33,  49,  65,  97,  129, 193,  257,  385,  513,  769,
                                             1025, 1537, 2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577};
constexpr std::array<int, 30> kDistExtra{0, 0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 5, 5, 6,
                                         6, 7, 7, 8, 8, 9, 9, 10, 10, 11, 11, 12, 12, 13, 13};

template <std::size_t N> std::size_t bucket(const std::array<unsigned, N> &base, unsigned v) {
    std::size_t i = N - 1;
    while (base[i] > v)
        --i;
    return i;
}

void match(BitWriter &w, unsigned length, unsigned distance) {
    std::size_t l = bucket(kLenBase, length);
    literal(w, static_cast<unsigned>(257 + l));
    w.bits(length - kLenBase[l], kLenExtra[l]);
    std::size_t d = bucket(kDistBase, distance);
    w.code(static_cast<uint32_t>(d), 5);
    w.bits(distance - kDistBase[d], kDistExtra[d]);
}

constexpr std::size_t kWindow = 32768, kMinMatch = 3, kMaxMatch = 258;

std::size_t match_length(const Bytes &in, std::size_t at, std::size_t from) {
    std::size_t n = 0, limit = std::min(kMaxMatch, in.size() - at);
    while (n < limit && in[from + n] == in[at + n])
        ++n;
    return n;
}

// One fixed-Huffman block over the whole input; the candidate of a 3-byte
// prefix is the last position it was seen at (one-entry hash buckets).
Bytes deflate_fixed(const Bytes &in) {
    BitWriter w;
    w.bits(1, 1); // BFINAL
    w.bits(1, 2); // BTYPE 01: fixed Huffman codes
    std::vector<std::size_t> last(1 << 15, SIZE_MAX);
    auto hash = [&in](std::size_t i) { return ((in[i] << 10) ^ (in[i + 1] << 5) ^ in[i + 2]) & 0x7FFF; };
    std::size_t i = 0;
    while (i < in.size()) {
        std::size_t len = 0, dist = 0;
        if (i + kMinMatch <= in.size()) {
            std::size_t h = hash(i), cand = last[h];
            last[h] = i;
            if (cand != SIZE_MAX && i - cand <= kWindow)
                len = match_length(in, i, cand), dist = i - cand;
            // A run of one byte: distance 1 covers it however long.
            if (i > 0 && len < kMaxMatch) {
                std::size_t run = match_length(in, i, i - 1);
                if (run > len)
                    len = run, dist = 1;
            }
        }
        if (len >= kMinMatch) {
            match(w, static_cast<unsigned>(len), static_cast<unsigned>(dist));
            for (std::size_t k = 1; k < len && i + k + kMinMatch <= in.size(); ++k)
                last[hash(i + k)] = i + k;
            i += len;
        } else {
            literal(w, in[i++]);
        }
    }
    literal(w, 256); // end of block
    return w.finish();
}

void put32(Bytes &out, uint32_t v) {
    for (int s = 24; s >= 0; s -= 8)
        out.push_back(static_cast<uint8_t>(v >> s));
}

void chunk(Bytes &out, const char *type, const Bytes &data) {
    put32(out, static_cast<uint32_t>(data.size()));
    std::size_t start = out.size();
    out.insert(out.end(), type, type + 4);
    out.insert(out.end(), data.begin(), data.end());
    put32(out, crc32(out.data() + start, out.size() - start));
}

void check(const IndexedImage &im) {
    if (im.width <= 0 || im.height <= 0)
        throw std::invalid_argument("png: the image is empty");
    if (im.pixels.size() != static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height))
        throw std::invalid_argument("png: " + std::to_string(im.pixels.size()) + " pixels for a " +
                                    std::to_string(im.width) + "x" + std::to_string(im.height) + " image");
    if (im.palette.empty() || im.palette.size() > 256)
        throw std::invalid_argument("png: the palette has 1 to 256 colours");
    for (uint8_t p : im.pixels)
        if (p >= im.palette.size())
            throw std::invalid_argument("png: pixel index " + std::to_string(p) + " is outside the palette");
}

} // namespace

uint32_t crc32(const uint8_t *data, std::size_t n, uint32_t crc) {
    static const std::array<uint32_t, 256> table = crc_table();
    crc = ~crc;
    for (std::size_t i = 0; i < n; ++i)
        crc = table[(crc ^ data[i]) & 0xFF] ^ (crc >> 8);
    return ~crc;
}

// RFC 1950 8.2; 5552 bytes is the longest run the sums cannot overflow in.
uint32_t adler32(const uint8_t *data, std::size_t n) {
    uint32_t a = 1, b = 0;
    while (n) {
        std::size_t k = std::min<std::size_t>(n, 5552);
        n -= k;
        for (; k; --k) {
            a += *data++;
            b += a;
        }
        a %= 65521;
        b %= 65521;
    }
    return (b << 16) | a;
}

// CMF 0x78: deflate, 32 KiB window; FLG 0x01 makes CMF*256+FLG a multiple of 31.
Bytes zlib_compress(const Bytes &raw) {
    Bytes out{0x78, 0x01};
    Bytes body = deflate_fixed(raw);
    out.insert(out.end(), body.begin(), body.end());
    put32(out, adler32(raw.data(), raw.size()));
    return out;
}

// Each row is preceded by filter type 0 (none).
Bytes encode_png(const IndexedImage &im) {
    check(im);
    Bytes out{0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    Bytes ihdr;
    put32(ihdr, static_cast<uint32_t>(im.width));
    put32(ihdr, static_cast<uint32_t>(im.height));
    ihdr.insert(ihdr.end(), {8, 3, 0, 0, 0}); // 8-bit, indexed, deflate, adaptive filters, no interlace
    chunk(out, "IHDR", ihdr);
    Bytes plte;
    for (const auto &rgb : im.palette)
        plte.insert(plte.end(), rgb.begin(), rgb.end());
    chunk(out, "PLTE", plte);
    Bytes raw;
    auto w = static_cast<std::size_t>(im.width);
    raw.reserve((w + 1) * static_cast<std::size_t>(im.height));
    for (std::size_t y = 0; y < static_cast<std::size_t>(im.height); ++y) {
        raw.push_back(0);
        raw.insert(raw.end(), im.pixels.begin() + static_cast<std::ptrdiff_t>(y * w),
                   im.pixels.begin() + static_cast<std::ptrdiff_t>((y + 1) * w));
    }
    chunk(out, "IDAT", zlib_compress(raw));
    chunk(out, "IEND", {});
    return out;
}

} // namespace scope
