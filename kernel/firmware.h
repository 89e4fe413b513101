// Loading firmware shared objects built by pic18-cc.  A FirmwareImage is a
// validated file; each FirmwareInstance is a private copy of it loaded
// through an anonymous memory file, so every MCU has its own globals and any
// number of instances of one firmware can run in one process.
#pragma once

#include "pic18_abi.h"

#include <memory>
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
    // Reads and checks the file; throws FirmwareError with a one-line reason.
    static std::shared_ptr<const FirmwareImage> load(const std::string &path);
    const std::string &path() const { return path_; }
    const std::vector<char> &bytes() const { return bytes_; }

private:
    std::string path_;
    std::vector<char> bytes_;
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
    void install(const pic18_rt *rt) { *rt_slot_ = rt; }
    Entry main() const { return main_; }
    Entry isr_high() const { return isr_high_; }
    Entry isr_low() const { return isr_low_; }

private:
    void resolve_entry_points();
    void release();
    void *symbol(const char *name, bool required) const;

    std::shared_ptr<const FirmwareImage> image_;
    void *handle_ = nullptr;
    int fd_ = -1;
    pic18_clock *clock_ = nullptr;
    const pic18_rt **rt_slot_ = nullptr;
    const pic18_pass_info *info_ = nullptr;
    Entry main_ = nullptr, isr_high_ = nullptr, isr_low_ = nullptr;
};

} // namespace pic18
