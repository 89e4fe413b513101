#include "kernel/elf_image.h"

#include "kernel/firmware.h"

#include <elf.h>

#include <cstring>

namespace pic18 {

namespace {

template <typename T> T read_struct(const std::vector<char> &b, uint64_t offset) {
    T v;
    std::memcpy(&v, b.data() + offset, sizeof v);
    return v;
}

#if defined(__x86_64__)
constexpr unsigned kHostMachine = EM_X86_64;
#elif defined(__aarch64__)
constexpr unsigned kHostMachine = EM_AARCH64;
#endif

} // namespace

void ElfImage::fail(const std::string &why) const { throw FirmwareError(path_ + ": " + why); }

ElfImage::ElfImage(std::string path, std::vector<char> bytes) : path_(std::move(path)), bytes_(std::move(bytes)) {
    if (bytes_.size() < sizeof(Elf64_Ehdr) || std::memcmp(bytes_.data(), ELFMAG, SELFMAG) != 0)
        fail("not a firmware file (not an ELF shared object; build it with pic18-cc)");
    auto h = read_struct<Elf64_Ehdr>(bytes_, 0);
    if (h.e_ident[EI_CLASS] != ELFCLASS64)
        fail("not a firmware file for this simulator (32-bit ELF; build it with pic18-cc for the host)");
    if (h.e_machine != kHostMachine || h.e_ident[EI_DATA] != ELFDATA2LSB)
        fail("built for another architecture (ELF machine " + std::to_string(h.e_machine) +
             "); build it with pic18-cc on this host");
    if (h.e_type != ET_DYN)
        fail("not a shared object (an executable or object file?); build it with pic18-cc");
    read_segments();
    read_sections();
}

// Every table and segment must lie inside the file: a truncated file would
// otherwise be mapped, and touching its missing pages is a bus error.
void ElfImage::read_segments() {
    auto h = read_struct<Elf64_Ehdr>(bytes_, 0);
    auto inside = [&](uint64_t offset, uint64_t size, const char *what) {
        if (offset > bytes_.size() || size > bytes_.size() - offset)
            fail(std::string("truncated or damaged: its ") + what + " ends at byte " + std::to_string(offset + size) +
                 " of a file of " + std::to_string(bytes_.size()) + " bytes");
    };
    if (h.e_phentsize != sizeof(Elf64_Phdr) || h.e_phnum == 0)
        fail("damaged: no valid program header table");
    inside(h.e_phoff, uint64_t{h.e_phnum} * sizeof(Elf64_Phdr), "program header table");
    for (unsigned i = 0; i < h.e_phnum; ++i) {
        auto p = read_struct<Elf64_Phdr>(bytes_, h.e_phoff + i * sizeof(Elf64_Phdr));
        if (p.p_type != PT_LOAD && p.p_type != PT_DYNAMIC)
            continue;
        inside(p.p_offset, p.p_filesz, p.p_type == PT_LOAD ? "loadable segment" : "dynamic section");
        if (p.p_type == PT_LOAD)
            loads_.push_back(
                {p.p_vaddr, p.p_offset, p.p_filesz, p.p_memsz, (p.p_flags & PF_W) != 0, (p.p_flags & PF_X) != 0});
    }
    if (h.e_shnum == 0)
        return;
    if (h.e_shentsize != sizeof(Elf64_Shdr))
        fail("damaged: bad section header size");
    inside(h.e_shoff, uint64_t{h.e_shnum} * sizeof(Elf64_Shdr), "section header table");
}

void ElfImage::read_sections() {
    auto h = read_struct<Elf64_Ehdr>(bytes_, 0);
    for (unsigned i = 0; i < h.e_shnum; ++i) {
        auto s = read_struct<Elf64_Shdr>(bytes_, h.e_shoff + i * sizeof(Elf64_Shdr));
        bool in_file =
            s.sh_type == SHT_NOBITS || (s.sh_offset <= bytes_.size() && s.sh_size <= bytes_.size() - s.sh_offset);
        if (!in_file)
            fail("truncated or damaged: section " + std::to_string(i) + " lies past the end of the file");
        sections_.push_back({s.sh_type, s.sh_offset, s.sh_size, s.sh_entsize, s.sh_link});
    }
}

std::vector<ElfImage::Symbol> ElfImage::symbols(uint32_t table_type) const {
    std::vector<Symbol> out;
    for (const Section &t : sections_) {
        if (t.type != table_type || t.entsize != sizeof(Elf64_Sym) || t.link >= sections_.size())
            continue;
        const Section &names = sections_[t.link];
        for (uint64_t off = t.offset; off + sizeof(Elf64_Sym) <= t.offset + t.size; off += sizeof(Elf64_Sym)) {
            auto s = read_struct<Elf64_Sym>(bytes_, off);
            if (s.st_name >= names.size)
                continue;
            const char *name = bytes_.data() + names.offset + s.st_name;
            out.push_back({std::string(name, strnlen(name, names.size - s.st_name)), s.st_value, s.st_size,
                           ELF64_ST_TYPE(s.st_info), s.st_shndx != SHN_UNDEF});
        }
    }
    return out;
}

std::optional<uint64_t> ElfImage::file_offset(uint64_t vaddr, uint64_t size) const {
    for (const Load &l : loads_)
        if (vaddr >= l.vaddr && vaddr - l.vaddr <= l.filesz && size <= l.filesz - (vaddr - l.vaddr))
            return l.offset + (vaddr - l.vaddr);
    return std::nullopt;
}

std::optional<std::vector<char>> ElfImage::dynamic_object(const std::string &name, std::size_t size) const {
    for (const Symbol &s : symbols(SHT_DYNSYM)) {
        if (s.name != name || !s.defined || s.size < size)
            continue;
        if (std::optional<uint64_t> at = file_offset(s.value, size))
            return std::vector<char>(bytes_.begin() + static_cast<long>(*at),
                                     bytes_.begin() + static_cast<long>(*at + size));
    }
    return std::nullopt;
}

std::optional<std::string> ElfImage::function_at(uint64_t offset) const {
    for (uint32_t table : {SHT_SYMTAB, SHT_DYNSYM})
        for (const Symbol &s : symbols(table))
            if (s.type == STT_FUNC && s.defined && offset >= s.value && offset - s.value < s.size)
                return s.name;
    return std::nullopt;
}

} // namespace pic18
