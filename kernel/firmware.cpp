#include "kernel/firmware.h"

#include <dlfcn.h>
#include <elf.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <fstream>
#include <iterator>

namespace pic18 {

namespace {

[[noreturn]] void fail(const std::string &path, const std::string &why) { throw FirmwareError(path + ": " + why); }

// The checks dlopen would make, with reasons a user understands.
void check_elf(const std::string &path, const std::vector<char> &b) {
    if (b.size() < sizeof(Elf64_Ehdr) || std::memcmp(b.data(), ELFMAG, SELFMAG) != 0)
        fail(path, "not a firmware file (not an ELF shared object; build it with pic18-cc)");
    Elf64_Ehdr h;
    std::memcpy(&h, b.data(), sizeof h);
    if (h.e_ident[EI_CLASS] != ELFCLASS64)
        fail(path, "not a firmware file for this simulator (32-bit ELF; build it with pic18-cc for the host)");
#if defined(__x86_64__)
    constexpr unsigned kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
    constexpr unsigned kHostMachine = EM_AARCH64;
#endif
    if (h.e_machine != kHostMachine)
        fail(path, "built for another architecture (ELF machine " + std::to_string(h.e_machine) +
                       "); build it with pic18-cc on this host");
    if (h.e_type != ET_DYN)
        fail(path, "not a shared object (an executable or object file?); build it with pic18-cc");
}

} // namespace

std::shared_ptr<const FirmwareImage> FirmwareImage::load(const std::string &path) {
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, std::string("cannot open: ") + std::strerror(errno));
    auto img = std::make_shared<FirmwareImage>();
    img->path_ = path;
    img->bytes_.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    check_elf(path, img->bytes_);
    FirmwareInstance probe(img); // resolves every entry point once, so errors show at load time
    return img;
}

FirmwareInstance::FirmwareInstance(std::shared_ptr<const FirmwareImage> image) : image_(std::move(image)) {
    const std::string &path = image_->path();
    int fd = memfd_create("pic18sim-firmware", MFD_CLOEXEC);
    if (fd < 0)
        fail(path, std::string("memfd_create: ") + std::strerror(errno));
    const std::vector<char> &b = image_->bytes();
    bool written = ::write(fd, b.data(), b.size()) == static_cast<ssize_t>(b.size());
    std::string proc = "/proc/self/fd/" + std::to_string(fd);
    // The descriptor stays open while the instance lives: glibc reuses an
    // already loaded object whose file name matches, and a closed fd's
    // /proc/self/fd name would come back for the next instance.
    handle_ = written ? dlopen(proc.c_str(), RTLD_NOW | RTLD_LOCAL) : nullptr;
    if (!handle_) {
        const char *err = dlerror();
        ::close(fd);
        fail(path, std::string("cannot load: ") + (err ? err : "short write"));
    }
    fd_ = fd;
    try {
        resolve_entry_points();
    } catch (...) {
        release();
        throw;
    }
}

void FirmwareInstance::resolve_entry_points() {
    const std::string &path = image_->path();

    info_ = static_cast<const pic18_pass_info *>(symbol("__pic18_pass_info", false));
    if (!info_ || info_->magic != PIC18_PASS_MAGIC)
        fail(path, "not a pic18sim firmware: it was not compiled with the pic18sim pass (use pic18-cc)");
    if (info_->abi_version != PIC18_ABI_VERSION)
        fail(path, "built for firmware ABI " + std::to_string(info_->abi_version) + ", this simulator speaks " +
                       std::to_string(PIC18_ABI_VERSION) + "; rebuild it");
    clock_ = static_cast<pic18_clock *>(symbol("__pic18_clock", true));
    rt_slot_ = static_cast<const pic18_rt **>(symbol("__pic18_rt", true));
    main_ = reinterpret_cast<Entry>(symbol("__pic18_main", false));
    if (!main_)
        fail(path, "the firmware has no main()");
    isr_high_ = reinterpret_cast<Entry>(symbol("__pic18_isr_high", false));
    isr_low_ = reinterpret_cast<Entry>(symbol("__pic18_isr_low", false));
}

FirmwareInstance::~FirmwareInstance() { release(); }

void FirmwareInstance::release() {
    if (handle_)
        dlclose(handle_);
    if (fd_ >= 0)
        ::close(fd_);
    handle_ = nullptr;
    fd_ = -1;
}

void *FirmwareInstance::symbol(const char *name, bool required) const {
    void *p = dlsym(handle_, name);
    if (!p && required)
        fail(image_->path(), std::string("missing ") + name + " (not linked with the pic18sim runtime stub)");
    return p;
}

} // namespace pic18
