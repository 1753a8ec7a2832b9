#include "module_file.hpp"

#include <elf.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstddef>
#include <cstring>
#include <map>
#include <vector>

namespace taut::detail {

namespace {

#if defined(__x86_64__)
constexpr std::uint16_t kMachine = EM_X86_64;
constexpr std::uint32_t kRelative = R_X86_64_RELATIVE, kAbsolute = R_X86_64_64;
#elif defined(__aarch64__)
constexpr std::uint16_t kMachine = EM_AARCH64;
constexpr std::uint32_t kRelative = R_AARCH64_RELATIVE, kAbsolute = R_AARCH64_ABS64;
#elif defined(__riscv) && __riscv_xlen == 64
constexpr std::uint16_t kMachine = EM_RISCV;
constexpr std::uint32_t kRelative = R_RISCV_RELATIVE, kAbsolute = R_RISCV_64;
#elif defined(__powerpc64__)
constexpr std::uint16_t kMachine = EM_PPC64;
constexpr std::uint32_t kRelative = R_PPC64_RELATIVE, kAbsolute = R_PPC64_ADDR64;
#else
#error "taut reads plugin modules as ELF files: add this machine's e_machine and relocation types here"
#endif
#if __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
constexpr unsigned char kByteOrder = ELFDATA2LSB;
#else
constexpr unsigned char kByteOrder = ELFDATA2MSB;
#endif
#ifndef SHT_RELR
#define SHT_RELR 19
#endif

constexpr std::uint64_t kMaxModuleBytes = std::uint64_t{1} << 30;
constexpr std::size_t kMaxStringBytes = 4096;

std::string machine_name(std::uint16_t m) {
  static const std::map<std::uint16_t, const char*> names = {
      {EM_X86_64, "x86-64"}, {EM_AARCH64, "aarch64"}, {EM_386, "i386"},   {EM_ARM, "arm"},
      {EM_RISCV, "riscv"},   {EM_PPC64, "ppc64"},     {EM_PPC, "ppc"},    {EM_S390, "s390"},
      {EM_MIPS, "mips"},     {EM_LOONGARCH, "loongarch"}};
  auto it = names.find(m);
  return (it == names.end() ? std::string("machine") : std::string(it->second)) + " (e_machine " +
         std::to_string(m) + ")";
}

// The file's bytes and the lookups the descriptor needs; every read is bounds-checked.
class Image {
 public:
  std::vector<unsigned char> bytes;
  const Elf64_Ehdr* header = nullptr;
  std::vector<Elf64_Phdr> segments;
  std::vector<Elf64_Shdr> sections;

  bool within(std::uint64_t offset, std::uint64_t size) const {
    return offset <= bytes.size() && size <= bytes.size() - offset;
  }
  // The file bytes at link-time address `addr`, or null unless [addr, addr + size)
  // lies in the file-backed part of a loadable segment with `flags`.
  const unsigned char* at(std::uint64_t addr, std::uint64_t size, std::uint32_t flags) const {
    for (const Elf64_Phdr& p : segments)
      if (p.p_type == PT_LOAD && (p.p_flags & flags) == flags && addr >= p.p_vaddr &&
          addr - p.p_vaddr <= p.p_filesz && size <= p.p_filesz - (addr - p.p_vaddr))
        return bytes.data() + p.p_offset + (addr - p.p_vaddr);
    return nullptr;
  }
  template <class T>
  std::vector<T> table(const Elf64_Shdr& s) const {
    std::vector<T> out(s.sh_entsize == sizeof(T) ? s.sh_size / sizeof(T) : 0);
    if (!out.empty()) std::memcpy(out.data(), bytes.data() + s.sh_offset, out.size() * sizeof(T));
    return out;
  }
};

std::string read_file(const std::filesystem::path& file, std::vector<unsigned char>& out) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) return std::string("cannot be loaded: ") + std::strerror(errno);
  struct stat st {};
  std::string error;
  if (::fstat(fd, &st) != 0) error = std::string("cannot be read: ") + std::strerror(errno);
  else if (!S_ISREG(st.st_mode)) error = "is not a regular file";
  else if (static_cast<std::uint64_t>(st.st_size) > kMaxModuleBytes) error = "is larger than 1 GiB";
  if (error.empty()) {
    out.resize(static_cast<std::size_t>(st.st_size));
    std::size_t got = 0;
    while (got < out.size()) {
      const ssize_t n = ::read(fd, out.data() + got, out.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) break;
      got += static_cast<std::size_t>(n);
    }
    out.resize(got);  // shrank while read: the checks below see what was read
  }
  ::close(fd);
  return error;
}

std::string size_error(const char* what, std::uint64_t end, std::size_t size) {
  return "is truncated or corrupt: " + std::string(what) + " ends at byte " + std::to_string(end) +
         " but the file has " + std::to_string(size) + " bytes";
}

// Header, segments and sections: everything dlopen would touch lies in the file.
std::string check_elf(Image& im) {
  const auto& b = im.bytes;
  if (b.size() < EI_NIDENT || std::memcmp(b.data(), ELFMAG, SELFMAG) != 0)
    return "is not an ELF file (" + std::to_string(b.size()) + " bytes, no ELF magic)";
  if (b[EI_DATA] != kByteOrder) return "has the wrong byte order for this machine";
  if (b.size() < 20) return size_error("the ELF header", 20, b.size());
  std::uint16_t machine;
  std::memcpy(&machine, b.data() + 18, sizeof machine);  // e_machine: same place in ELF32 and ELF64
  if (machine != kMachine)
    return "wrong architecture: built for " + machine_name(machine) + ", this taut runs on " +
           machine_name(kMachine);
  if (b[EI_CLASS] != ELFCLASS64) return "is not a 64-bit ELF file";
  if (b.size() < sizeof(Elf64_Ehdr)) return size_error("the ELF header", sizeof(Elf64_Ehdr), b.size());
  im.header = reinterpret_cast<const Elf64_Ehdr*>(b.data());
  const Elf64_Ehdr& h = *im.header;
  if (h.e_type != ET_DYN) return "is not a shared object (ELF type " + std::to_string(h.e_type) + ")";
  if (h.e_phnum == 0 || h.e_phentsize != sizeof(Elf64_Phdr)) return "has no usable program header table";
  if (!im.within(h.e_phoff, std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr)))
    return size_error("the program header table", h.e_phoff + std::uint64_t{h.e_phnum} * sizeof(Elf64_Phdr),
                      b.size());
  im.segments.resize(h.e_phnum);
  std::memcpy(im.segments.data(), b.data() + h.e_phoff, h.e_phnum * sizeof(Elf64_Phdr));
  for (const Elf64_Phdr& p : im.segments)
    if (p.p_type == PT_LOAD && (!im.within(p.p_offset, p.p_filesz) || p.p_filesz > p.p_memsz))
      return size_error("a loadable segment", p.p_offset + p.p_filesz, b.size());
  if (h.e_shnum == 0 || h.e_shentsize != sizeof(Elf64_Shdr))
    return "has no section header table (taut reads the descriptor through it)";
  if (!im.within(h.e_shoff, std::uint64_t{h.e_shnum} * sizeof(Elf64_Shdr)))
    return size_error("the section header table", h.e_shoff + std::uint64_t{h.e_shnum} * sizeof(Elf64_Shdr),
                      b.size());
  im.sections.resize(h.e_shnum);
  std::memcpy(im.sections.data(), b.data() + h.e_shoff, h.e_shnum * sizeof(Elf64_Shdr));
  for (const Elf64_Shdr& s : im.sections)
    if (s.sh_type != SHT_NOBITS && !im.within(s.sh_offset, s.sh_size))
      return size_error("a section", s.sh_offset + s.sh_size, b.size());
  return {};
}

// The descriptor symbol's link-time address, or 0.
std::uint64_t find_descriptor(const Image& im, std::string& error) {
  for (const Elf64_Shdr& s : im.sections) {
    if (s.sh_type != SHT_DYNSYM) continue;
    if (s.sh_link >= im.sections.size()) break;
    const Elf64_Shdr& names = im.sections[s.sh_link];
    for (const Elf64_Sym& sym : im.table<Elf64_Sym>(s)) {
      if (sym.st_shndx == SHN_UNDEF || sym.st_name >= names.sh_size) continue;
      const char* name = reinterpret_cast<const char*>(im.bytes.data() + names.sh_offset + sym.st_name);
      const std::size_t room = names.sh_size - sym.st_name;
      const char kName[] = "taut_plugin_descriptor";
      if (room < sizeof kName || std::memcmp(name, kName, sizeof kName) != 0) continue;
      if (sym.st_size != 0 && sym.st_size < sizeof(std::uint32_t)) break;
      return sym.st_value;
    }
  }
  error = "no taut_plugin_descriptor symbol (not a taut plugin?)";
  return 0;
}

// Where each pointer field of the descriptor points, from the module's relocations.
struct Pointer {
  std::uint64_t field = 0;   // link-time address of the field
  std::uint64_t target = 0;  // what it points to
  bool relocated = false, outside = false;
};

void resolve(const Image& im, std::vector<Pointer>& ptrs) {
  auto in_place = [&](std::uint64_t field) {
    std::uint64_t v = 0;
    if (const unsigned char* p = im.at(field, sizeof v, 0)) std::memcpy(&v, p, sizeof v);
    return v;
  };
  for (Pointer& p : ptrs) p.target = in_place(p.field);
  auto apply = [&](std::uint64_t offset, std::uint32_t type, std::uint32_t sym_index, std::int64_t addend,
                   const Elf64_Shdr& reloc_section) {
    for (Pointer& p : ptrs) {
      if (p.field != offset) continue;
      p.relocated = true;
      if (type == kRelative) {
        p.target = static_cast<std::uint64_t>(addend);
        continue;
      }
      p.outside = true;  // unless an absolute relocation against a symbol the module defines
      if (type != kAbsolute || reloc_section.sh_link >= im.sections.size()) continue;
      const auto symbols = im.table<Elf64_Sym>(im.sections[reloc_section.sh_link]);
      if (sym_index < symbols.size() && symbols[sym_index].st_shndx != SHN_UNDEF) {
        p.target = symbols[sym_index].st_value + static_cast<std::uint64_t>(addend);
        p.outside = false;
      }
    }
  };
  for (const Elf64_Shdr& s : im.sections) {
    if (s.sh_type == SHT_RELA)
      for (const Elf64_Rela& r : im.table<Elf64_Rela>(s))
        apply(r.r_offset, ELF64_R_TYPE(r.r_info), ELF64_R_SYM(r.r_info), r.r_addend, s);
    if (s.sh_type == SHT_REL)
      for (const Elf64_Rel& r : im.table<Elf64_Rel>(s))
        apply(r.r_offset, ELF64_R_TYPE(r.r_info), ELF64_R_SYM(r.r_info),
              static_cast<std::int64_t>(in_place(r.r_offset)), s);
    if (s.sh_type == SHT_RELR) {  // packed RELATIVE relocations, addend in place
      std::uint64_t next = 0;
      for (const std::uint64_t word : im.table<std::uint64_t>(s)) {
        if ((word & 1) == 0) {
          apply(word, kRelative, 0, static_cast<std::int64_t>(in_place(word)), s);
          next = word + 8;
          continue;
        }
        for (std::uint64_t bits = word >> 1, at = next; bits; bits >>= 1, at += 8)
          if (bits & 1) apply(at, kRelative, 0, static_cast<std::int64_t>(in_place(at)), s);
        next += 63 * 8;
      }
    }
  }
  // Not relocated yet not null: an absolute address, which a shared object cannot know.
  for (Pointer& p : ptrs)
    if (!p.relocated && p.target != 0) p.outside = true;
}

// A NUL-terminated string at `addr` inside a readable segment.
bool read_string(const Image& im, std::uint64_t addr, std::string& out) {
  for (std::size_t n = 0; n < kMaxStringBytes; ++n) {
    const unsigned char* c = im.at(addr + n, 1, PF_R);
    if (!c) return false;
    if (*c == 0) return true;
    out.push_back(static_cast<char>(*c));
  }
  return false;
}

}  // namespace

PluginDescriptor ModuleFile::view() const {
  return {abi_version, fingerprint_at ? fingerprint.c_str() : nullptr, kind,
          type_at ? type.c_str() : nullptr, summary_at ? summary.c_str() : nullptr,
          create_at ? +[]() -> Plugin* { return nullptr; } : nullptr};
}

ModuleFile read_module_file(const std::filesystem::path& file) {
  ModuleFile m;
  Image im;
  if (m.error = read_file(file, im.bytes); !m.error.empty()) return m;
  if (m.error = check_elf(im); !m.error.empty()) return m;
  m.descriptor_at = find_descriptor(im, m.error);
  if (!m.error.empty()) return m;
  const unsigned char* d = im.at(m.descriptor_at, sizeof(std::uint32_t), PF_R);
  if (!d) {
    m.error = "its taut_plugin_descriptor is not constant data in the module (use TAUT_REGISTER_PLUGIN)";
    return m;
  }
  std::memcpy(&m.abi_version, d, sizeof m.abi_version);
  if (m.abi_version != kPluginAbiVersion) return m;
  d = im.at(m.descriptor_at, sizeof(PluginDescriptor), PF_R);
  if (!d) {
    m.error = "its taut_plugin_descriptor is not constant data in the module (use TAUT_REGISTER_PLUGIN)";
    return m;
  }
  std::memcpy(&m.kind, d + offsetof(PluginDescriptor, kind), sizeof m.kind);
  struct Field {
    const char* name;
    std::size_t offset;
    std::string* text;  // null for `create`
    std::uint64_t* at;
  };
  const Field fields[] = {
      {"fingerprint", offsetof(PluginDescriptor, fingerprint), &m.fingerprint, &m.fingerprint_at},
      {"type_name", offsetof(PluginDescriptor, type_name), &m.type, &m.type_at},
      {"summary", offsetof(PluginDescriptor, summary), &m.summary, &m.summary_at},
      {"create", offsetof(PluginDescriptor, create), nullptr, &m.create_at}};
  std::vector<Pointer> ptrs;
  for (const Field& f : fields) ptrs.push_back({m.descriptor_at + f.offset});
  resolve(im, ptrs);
  for (std::size_t i = 0; i < ptrs.size(); ++i) {
    const Field& f = fields[i];
    const Pointer& p = ptrs[i];
    const std::string bad = std::string("its descriptor's ") + f.name + " points outside the module";
    if (p.outside) {
      m.error = bad;
      return m;
    }
    *f.at = p.target;
    if (p.target == 0) continue;
    if (f.text ? !read_string(im, p.target, *f.text) : !im.at(p.target, 1, PF_X)) {
      m.error = bad + (f.text ? "'s readable data (or is not NUL-terminated there)" : "'s code");
      return m;
    }
  }
  return m;
}

}  // namespace taut::detail
