// A firmware file's ELF structure, read from its bytes without mapping or
// running any of it: the loader checks a file with it before dlopen (whose
// constructors would run foreign code, and whose mmap of a truncated file
// would fault), and names the function a firmware fault happened in.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace pic18 {

class ElfImage {
public:
    // Checks the headers, the segments and the section table against the
    // file's size; throws FirmwareError("PATH: reason") when they disagree.
    ElfImage(std::string path, std::vector<char> bytes);
    const std::string &path() const { return path_; }
    const std::vector<char> &bytes() const { return bytes_; }

    // The file bytes of a defined dynamic symbol's object, if it has one of
    // at least `size` bytes inside a loaded segment.
    std::optional<std::vector<char>> dynamic_object(const std::string &name, std::size_t size) const;
    // The function (from the full symbol table, if the file has one) whose
    // code holds this offset from the load address.
    std::optional<std::string> function_at(uint64_t offset) const;

    // A loadable segment: where it goes from the load address, where its
    // bytes lie in the file, and whether the loader maps it writable.
    struct Load {
        uint64_t vaddr, offset, filesz, memsz;
        bool writable, executable;
    };
    const std::vector<Load> &loads() const { return loads_; }

private:
    struct Section {
        uint32_t type;
        uint64_t offset, size, entsize;
        uint32_t link;
    };
    struct Symbol {
        std::string name;
        uint64_t value, size;
        unsigned type;
        bool defined;
    };

    [[noreturn]] void fail(const std::string &why) const;
    void read_segments();
    void read_sections();
    std::vector<Symbol> symbols(uint32_t table_type) const;
    std::optional<uint64_t> file_offset(uint64_t vaddr, uint64_t size) const;

    std::string path_;
    std::vector<char> bytes_;
    std::vector<Load> loads_;
    std::vector<Section> sections_;
};

} // namespace pic18
