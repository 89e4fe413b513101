#include "plant/toml_file.h"

#include <stdexcept>

namespace pic18 {

namespace {

// The line a TOML error is on, to quote it: toml++ says what it expected
// at which column, the line shows the key.
std::string line_of(std::string_view text, std::size_t line) {
    std::size_t begin = 0;
    for (std::size_t n = 1; n < line; ++n) {
        std::size_t newline = text.find('\n', begin);
        if (newline == std::string_view::npos)
            return "";
        begin = newline + 1;
    }
    return std::string(text.substr(begin, text.find('\n', begin) - begin));
}

} // namespace

void toml_fail(const std::string &origin, const toml::source_region &at, const std::string &what) {
    throw std::runtime_error(origin + ":" + std::to_string(at.begin.line) + ": " + what);
}

toml::table toml_parse(const std::string &text, const std::string &origin) {
    try {
        return toml::parse(text, std::string_view(origin));
    } catch (const toml::parse_error &e) {
        toml_fail(origin, e.source(),
                  std::string(e.description()) + " in '" + line_of(text, e.source().begin.line) + "'");
    }
}

} // namespace pic18
