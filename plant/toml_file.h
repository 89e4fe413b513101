// Shared by the plant's TOML files (servos.conf, body.toml): errors as
// "origin:line: what", the way a compiler names a place.
#pragma once

#include <toml++/toml.h>

#include <string>

namespace pic18 {

[[noreturn]] void toml_fail(const std::string &origin, const toml::source_region &at, const std::string &what);

// Parses `text`; a parse error becomes toml_fail with the offending line quoted.
toml::table toml_parse(const std::string &text, const std::string &origin);

} // namespace pic18
