#include "kernel/firmware.h"

#include <dlfcn.h>
#include <link.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <iterator>

namespace pic18 {

namespace {

[[noreturn]] void fail(const std::string &path, const std::string &why) { throw FirmwareError(path + ": " + why); }

// Far more than any firmware built for a 32 KiB part; a bound, so that a
// wrong path (a disk image, /dev/zero) is refused instead of read forever.
constexpr std::uintmax_t kMaxFileBytes = 64u << 20;

std::vector<char> read_file(const std::string &path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0)
        fail(path, std::string("cannot open: ") + std::strerror(errno));
    if (S_ISDIR(st.st_mode))
        fail(path, "is a directory, not a firmware file");
    if (!S_ISREG(st.st_mode))
        fail(path, "not a regular file (a device, pipe or socket?), not a firmware file");
    if (static_cast<std::uintmax_t>(st.st_size) > kMaxFileBytes)
        fail(path, "too large for a firmware file (" + std::to_string(st.st_size) + " bytes)");
    std::ifstream in(path, std::ios::binary);
    if (!in)
        fail(path, std::string("cannot open: ") + std::strerror(errno));
    return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

int memory_file(const std::string &path, const std::vector<char> &bytes) {
    int fd = memfd_create("pic18sim-firmware", MFD_CLOEXEC);
    if (fd < 0)
        fail(path, std::string("memfd_create: ") + std::strerror(errno));
    if (::write(fd, bytes.data(), bytes.size()) != static_cast<ssize_t>(bytes.size())) {
        ::close(fd);
        fail(path, "cannot load: short write to its memory file");
    }
    return fd;
}

// The marker the pass leaves, read from the file: a shared object without it
// is refused before dlopen could run its constructors.
void check_marker(const ElfImage &elf) {
    std::optional<std::vector<char>> raw = elf.dynamic_object("__pic18_pass_info", 2 * sizeof(uint32_t));
    uint32_t magic = 0, abi = 0;
    if (raw) {
        std::memcpy(&magic, raw->data(), sizeof magic);
        std::memcpy(&abi, raw->data() + sizeof magic, sizeof abi);
    }
    if (magic != PIC18_PASS_MAGIC)
        fail(elf.path(), "not a pic18sim firmware: it was not compiled with the pic18sim pass (use pic18-cc)");
    if (abi != PIC18_ABI_VERSION)
        fail(elf.path(), "built for firmware ABI " + std::to_string(abi) + ", this simulator speaks " +
                             std::to_string(PIC18_ABI_VERSION) + "; rebuild it");
}

} // namespace

std::shared_ptr<const FirmwareImage> FirmwareImage::load(const std::string &path) {
    auto img = std::make_shared<FirmwareImage>(ElfImage(path, read_file(path)));
    check_marker(img->elf());
    FirmwareInstance probe(img); // resolves every entry point once, so errors show at load time
    return img;
}

FirmwareImage::FirmwareImage(ElfImage elf) : elf_(std::move(elf)), shared_fd_(memory_file(path(), bytes())) {}

FirmwareImage::~FirmwareImage() { ::close(shared_fd_); }

FirmwareInstance::FirmwareInstance(std::shared_ptr<const FirmwareImage> image) : image_(std::move(image)) {
    const std::string &path = image_->path();
    // A file of its own: glibc loads a file it has loaded already only once
    // (it compares names and inodes).  The descriptor stays open while the
    // instance lives, or its /proc/self/fd name would come back for the next.
    int fd = memory_file(path, image_->bytes());
    std::string proc = "/proc/self/fd/" + std::to_string(fd);
    handle_ = dlopen(proc.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
        const char *err = dlerror();
        ::close(fd);
        fail(path, std::string("cannot load: ") + (err ? err : "dlopen failed"));
    }
    fd_ = fd;
    try {
        resolve_entry_points();
        share_read_only_segments();
    } catch (...) {
        release();
        throw;
    }
}

void FirmwareInstance::resolve_entry_points() {
    const std::string &path = image_->path();

    // check_marker has read the marker from the file already.
    info_ = static_cast<const pic18_pass_info *>(symbol("__pic18_pass_info", true));
    area_ = static_cast<pic18_rt_area *>(symbol("__pic18_rt", true));
    clock_ = static_cast<pic18_clock *>(symbol("__pic18_clock", true));
    if (reinterpret_cast<uintptr_t>(area_) % PIC18_RT_PAGE != 0 || clock_ != &area_->clock)
        fail(path, "its runtime area is not laid out as this simulator's (not linked with its runtime stub?)");
    main_ = reinterpret_cast<Entry>(symbol("__pic18_main", false));
    if (!main_)
        fail(path, "the firmware has no main()");
    isr_high_ = reinterpret_cast<Entry>(symbol("__pic18_isr_high", false));
    isr_low_ = reinterpret_cast<Entry>(symbol("__pic18_isr_low", false));
}

// The pages of each read-only segment are mapped again from the image's
// memory file, which holds the same bytes: the instances then run one copy
// of the code.  Not a page a writable segment shares, nor one past the end
// of the file, nor where the loaded bytes differ from the file's (a
// relocation wrote there): those stay private.
void FirmwareInstance::share_read_only_segments() {
    link_map *map = nullptr;
    long page_size = sysconf(_SC_PAGESIZE);
    if (dlinfo(handle_, RTLD_DI_LINKMAP, &map) != 0 || page_size <= 0)
        return;
    auto page = static_cast<uint64_t>(page_size);
    const std::vector<char> &bytes = image_->bytes();
    const std::vector<ElfImage::Load> &loads = image_->elf().loads();
    auto writable_page = [&](uint64_t p) {
        return std::any_of(loads.begin(), loads.end(), [&](const ElfImage::Load &w) {
            return w.writable && p + page > w.vaddr && p < w.vaddr + w.memsz;
        });
    };
    for (const ElfImage::Load &l : loads) {
        if (l.writable || l.filesz == 0 || l.memsz != l.filesz || (l.offset - l.vaddr) % page != 0)
            continue;
        uint64_t begin = l.vaddr / page * page, end = (l.vaddr + l.filesz + page - 1) / page * page;
        while (begin < end && writable_page(begin))
            begin += page;
        while (end > begin && (writable_page(end - page) || l.offset - l.vaddr + end > bytes.size()))
            end -= page;
        if (begin >= end)
            continue;
        char *at = reinterpret_cast<char *>(map->l_addr + begin);
        uint64_t offset = l.offset - l.vaddr + begin;
        if (std::memcmp(at, bytes.data() + offset, end - begin) != 0)
            continue;
        int prot = PROT_READ | (l.executable ? PROT_EXEC : 0);
        // A failed MAP_FIXED may have unmapped the range: the instance is unusable then.
        if (mmap(at, end - begin, prot, MAP_PRIVATE | MAP_FIXED, image_->shared_fd(), static_cast<off_t>(offset)) ==
            MAP_FAILED)
            fail(image_->path(), std::string("cannot map its code: ") + std::strerror(errno));
    }
}

void FirmwareInstance::install(const pic18_rt *rt) {
    long page = sysconf(_SC_PAGESIZE);
    if (page <= 0 || PIC18_RT_PAGE % page != 0)
        fail(image_->path(), "this host's page size (" + std::to_string(page) + ") does not divide the runtime's " +
                                 std::to_string(PIC18_RT_PAGE));
    if (mprotect(area_, PIC18_RT_PAGE, PROT_READ | PROT_WRITE) != 0)
        fail(image_->path(), std::string("mprotect: ") + std::strerror(errno));
    area_->rt = rt;
    if (mprotect(area_, PIC18_RT_PAGE, PROT_READ) != 0 || mprotect(area_->guard, PIC18_RT_PAGE, PROT_NONE) != 0)
        fail(image_->path(), std::string("mprotect: ") + std::strerror(errno));
}

bool FirmwareInstance::in_runtime_area(uintptr_t address) const {
    auto base = reinterpret_cast<uintptr_t>(area_);
    return address >= base && address - base < sizeof(pic18_rt_area);
}

std::optional<std::string> FirmwareInstance::function_at(uintptr_t pc) const {
    link_map *map = nullptr;
    if (dlinfo(handle_, RTLD_DI_LINKMAP, &map) != 0 || pc < map->l_addr)
        return std::nullopt;
    return image_->elf().function_at(pc - map->l_addr);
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
