// Loading firmware shared objects built by pic18-cc.  A FirmwareImage is a
// validated file; each FirmwareInstance is a private copy of it loaded
// through an anonymous memory file, so every MCU has its own globals and any
// number of instances of one firmware can run in one process.  The copies
// share one firmware's code and constants in host memory (and so in the
// host's caches): only the writable segments are each instance's own.
#pragma once

#include "kernel/elf_image.h"
#include "pic18_abi.h"

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace pic18 {

class FirmwareError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class FirmwareImage {
public:
    // Reads and checks the file (its ELF structure and the pass's marker,
    // before any of it is mapped); throws FirmwareError with a one-line reason.
    static std::shared_ptr<const FirmwareImage> load(const std::string &path);
    // Keeps the bytes in an anonymous memory file too: the instances map
    // their read-only segments from it (FirmwareInstance).
    explicit FirmwareImage(ElfImage elf);
    ~FirmwareImage();
    FirmwareImage(const FirmwareImage &) = delete;
    FirmwareImage &operator=(const FirmwareImage &) = delete;
    const std::string &path() const { return elf_.path(); }
    const std::vector<char> &bytes() const { return elf_.bytes(); }
    const ElfImage &elf() const { return elf_; }
    int shared_fd() const { return shared_fd_; }

private:
    ElfImage elf_;
    int shared_fd_ = -1;
};

class FirmwareInstance {
public:
    using Entry = void (*)();

    explicit FirmwareInstance(std::shared_ptr<const FirmwareImage> image);
    ~FirmwareInstance();
    FirmwareInstance(const FirmwareInstance &) = delete;
    FirmwareInstance &operator=(const FirmwareInstance &) = delete;

    const FirmwareImage &image() const { return *image_; }
    pic18_clock *clock() const { return clock_; }
    const pic18_pass_info &info() const { return *info_; }
    // Points the firmware at its runtime table, then makes that pointer's
    // page read-only and the page after the clock inaccessible.
    void install(const pic18_rt *rt);
    // Whether a host address lies in the simulator's pages inside the
    // firmware (struct pic18_rt_area).
    bool in_runtime_area(uintptr_t address) const;
    // The firmware function holding a host code address, if it is known.
    std::optional<std::string> function_at(uintptr_t pc) const;
    Entry main() const { return main_; }
    Entry isr_high() const { return isr_high_; }
    Entry isr_low() const { return isr_low_; }

private:
    void resolve_entry_points();
    void share_read_only_segments();
    void release();
    void *symbol(const char *name, bool required) const;

    std::shared_ptr<const FirmwareImage> image_;
    void *handle_ = nullptr;
    int fd_ = -1;
    pic18_clock *clock_ = nullptr;
    pic18_rt_area *area_ = nullptr;
    const pic18_pass_info *info_ = nullptr;
    Entry main_ = nullptr, isr_high_ = nullptr, isr_low_ = nullptr;
};

} // namespace pic18
