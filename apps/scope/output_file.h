// A file the scope writes after its run: opened before it, so that a path
// that cannot be opened is a usage error at once, and written at the end,
// where a failure (a full disk, /dev/full) names the file and the cause.
#pragma once

#include "scope/png.h"

#include <cstdio>
#include <memory>
#include <string>

namespace scope {

class OutputFile {
public:
    // Throws UsageError "cannot write PATH: <cause>".
    explicit OutputFile(std::string path);
    // Writes `bytes` and closes the file; throws pic18::SimError
    // "cannot write PATH: <cause>" if the bytes did not all reach it.
    void write_and_close(const Bytes &bytes);

private:
    [[noreturn]] void fail() const;

    struct Close {
        void operator()(std::FILE *f) const { std::fclose(f); }
    };
    std::string path_;
    std::unique_ptr<std::FILE, Close> file_;
};

} // namespace scope
