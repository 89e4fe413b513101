#include "scope/output_file.h"

#include "mcu/mcu.h"
#include "scope/options.h"

#include <cerrno>
#include <cstring>

namespace scope {

OutputFile::OutputFile(std::string path) : path_(std::move(path)), file_(std::fopen(path_.c_str(), "wb")) {
    if (!file_)
        throw UsageError("cannot write " + path_ + ": " + std::strerror(errno));
}

// stdio buffers: a full device shows at the flush, if not at the write.
void OutputFile::write_and_close(const Bytes &bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), file_.get()) != bytes.size() || std::fflush(file_.get()) != 0)
        fail();
    if (std::fclose(file_.release()) != 0)
        fail();
}

void OutputFile::fail() const { throw pic18::SimError("cannot write " + path_ + ": " + std::strerror(errno)); }

} // namespace scope
